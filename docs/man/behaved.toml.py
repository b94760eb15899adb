#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""behaved.toml(5) from the parser's own key list and the shipped, commented config.

Usage: behaved.toml.py SHIPPED_CONFIG KEYS_TSV VERSION OUT

KEYS_TSV is behave_config_keys's output (every key the parser reads, with the values it
accepts); the shipped config gives each key's default and meaning. A key the parser reads
that the shipped config does not show, or the other way round, fails the build: the page
cannot fall behind the parser.
"""
import re
import sys

KEY = re.compile(r'^(#\s*)?([a-z_]+)\s*=\s*(.*)$')
TABLE = re.compile(r'^\[\[?([a-z_.]+)\]\]?\s*(#.*)?$')
TABLE_NOTE = re.compile(r'^#\s*\[([a-z_.]+)\]:\s*(.*)$')
DAEMON_TABLES = ('robot', 'control', 'socket', 'plugins', 'behaviour')


def split_value(text):
    """'1.5   # for this long' -> ('1.5', 'for this long'), minding quotes."""
    quoted = False
    for i, ch in enumerate(text):
        if ch == '"':
            quoted = not quoted
        elif ch == '#' and not quoted:
            return text[:i].strip(), text[i + 1:].strip()
    return text.strip(), ''


def read_shipped(path):
    """{table: [(key, default, meaning)]}, with params per behaviour as 'params:NAME'."""
    tables, order = {}, []
    table, behaviour, seen_behaviours = None, None, 0
    last, prose = None, []
    lines = open(path, encoding='utf-8').read().splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        i += 1
        stripped = line.strip()
        m = TABLE.match(line)
        if m:
            name = m.group(1)
            if name == 'behaviour':
                seen_behaviours += 1
                table = 'behaviour' if seen_behaviours == 1 else None
            elif name == 'behaviour.params':
                table = 'params:' + (behaviour or '?')
            else:
                table = name
            last, prose = None, []
            continue
        m = TABLE_NOTE.match(stripped)
        if m and table:
            key = m.group(1).split('.')[-1]
            tables.setdefault(table, []).append([key, '', m.group(2)])
            last = tables[table][-1]
            continue
        if line.startswith((' ', '\t')) and stripped.startswith('#') and last:
            last[2] += ' ' + stripped.lstrip('#').strip()
            continue
        m = KEY.match(line)
        if m:
            key, rest = m.group(2), m.group(3)
            if rest.startswith('[') and ']' not in rest:  # an array over several lines
                while i < len(lines) and ']' not in rest:
                    rest += ' ' + lines[i].lstrip('#').strip()
                    i += 1
            value, meaning = split_value(rest)
            if key == 'name' and seen_behaviours:
                behaviour = value.strip('"')
            if table:
                if table not in tables:
                    order.append(table)
                if table.startswith('params:') and prose:  # a note on the keys below
                    tables.setdefault(table, []).append(['', '', ' '.join(prose)])
                    prose = []
                meaning = ' '.join(prose + [meaning]).strip()
                tables.setdefault(table, []).append([key, value, meaning])
                last = tables[table][-1]
            prose = []
            continue
        if stripped.startswith('#'):
            if table and stripped.lstrip('#').strip():
                prose.append(stripped.lstrip('#').strip())
            last = None
        elif not stripped:
            last, prose = None, []
    return tables


def roff(text):
    text = text.replace('\\', '\\e').replace('-', '\\-')
    return '\\&' + text if text.startswith(('.', "'")) else text


def entry(out, key, default, values, meaning):
    if not key:
        out += ['.PP', roff(meaning)]
        return
    out.append('.TP')
    out.append('.B ' + roff(key))
    parts = []
    if default:
        parts.append('Default: ' + roff(default) + '.')
    if values:
        parts.append('Values: ' + roff(values) + '.')
    if meaning:
        meaning = re.sub(r'^' + re.escape(key) + r':\s*', '', meaning).rstrip(':,')
        parts.append(roff(meaning if meaning.endswith(('.', ')')) else meaning + '.'))
    out.append(' '.join(parts))


def main():
    shipped_path, keys_path, version, out_path = sys.argv[1:5]
    catalogue = {}
    retired = []
    for line in open(keys_path, encoding='utf-8'):
        key, _, values = line.rstrip('\n').partition('\t')
        if '.' not in key:
            continue  # a table itself
        if values.startswith('ignored'):
            retired.append(key)
            continue
        catalogue[key] = values
    tables = read_shipped(shipped_path)
    shown = {f'{t}.{k}' for t in DAEMON_TABLES for k, _, _ in tables.get(t, [])}
    problems = [f'{k}: read by the parser but not in {shipped_path}'
                for k in catalogue if k not in shown]
    problems += [f'{k}: in {shipped_path} but not read by the parser'
                 for k in sorted(shown) if k not in catalogue]
    if problems:
        sys.exit('behaved.toml.py: ' + '\n  '.join(problems))

    out = [f'.TH BEHAVED.TOML 5 "2026-12-17" "behave {version}" "File Formats"',
           '.SH NAME',
           'behaved.toml \\- configuration of behaved, the iRobot Create 2 behaviour daemon',
           '.SH DESCRIPTION',
           '.BR behaved (8)',
           'reads one TOML file,',
           '.I /etc/behaved/behaved.toml',
           'by default. Every key is optional and defaults to the value given here. An',
           'unknown key, a value of the wrong type or out of range, and',
           '.B nan',
           'are errors that name',
           '.IR file:line:column',
           'and the key; the daemon does not start on them, and a reload keeps the running',
           'configuration.',
           '.B behaved \\-\\-check\\-config',
           'checks a file and loads and configures its plugins.',
           '.PP',
           'This page is generated from the parser\'s own list of keys and the values it',
           'accepts, and from the shipped configuration\'s comments.']
    titles = {'robot': 'the serial link and the robot', 'control': 'the control loop',
              'socket': 'the API socket', 'plugins': 'where plugins come from',
              'behaviour': 'one behaviour, in priority order (highest first)'}
    for table in DAEMON_TABLES:
        header = '[[behaviour]]' if table == 'behaviour' else f'[{table}]'
        out.append(f'.SH {header}')
        out.append(titles[table] + '.')
        for key, default, meaning in tables[table]:
            entry(out, key, default, catalogue.get(f'{table}.{key}', ''), meaning)
    out.append('.SH THE SHIPPED BEHAVIOURS\' PARAMETERS')
    out.append('Each plugin reads its own')
    out.append('.B [behaviour.params]')
    out.append('and refuses a key it does not know, naming its position. The shipped')
    out.append('configuration sets these (commented ones show their defaults):')
    for table, rows in tables.items():
        if table.startswith('params:'):
            out.append('.SS ' + roff(table.split(':', 1)[1]))
            for key, default, meaning in rows:
                entry(out, key, default, '', meaning)
    if retired:
        out.append('.SH KEYS NO LONGER USED')
        out.append('Still accepted, so that older files load, and ignored:')
        out.append(', '.join(roff(k) for k in retired) + '.')
    out += ['.SH FILES', '.TP', '.I /etc/behaved/behaved.toml',
            'The configuration (a conffile: edits survive upgrades).',
            '.SH SEE ALSO', '.BR behaved (8),', '.BR behavectl (1),', '.BR behave\\-sim (1).']
    with open(out_path, 'w', encoding='utf-8') as f:
        f.write('\n'.join(out) + '\n')


if __name__ == '__main__':
    main()
