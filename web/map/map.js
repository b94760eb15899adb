// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The live map (docs/mqtt.md): subscribes to <prefix>/+/# on the broker's WebSocket listener
// and keeps one card per robot. Payloads come from the network, so they are shown as text
// only, never as markup.
'use strict';

const params = new URLSearchParams(location.search);
const broker = params.get('broker') ||
  `ws://${location.hostname || '127.0.0.1'}:${location.port || 9001}`;
const prefix = params.get('prefix') || 'behave';
const maxPoints = 20000;          // per robot; the oldest go first
const minStepMm = 10;             // a pose closer than this to the last point adds nothing
const robotRadiusMm = 174;        // the Create 2's footprint (create2-oi.md)
const minSpanMm = 3000;           // the least the map shows, so a new path is not all robot
const colours = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b',
                 '#e377c2', '#7f7f7f', '#bcbd22'];
const commands = [['Start', 'start'], ['Stop', 'stop'], ['Dock', 'return_to_base'],
                  ['Locate', 'locate']];
const robots = new Map();
let nextId = 1;

const client = mqtt.connect(broker, {
  clientId: 'behave-map-' + Math.random().toString(16).slice(2, 10),
  reconnectPeriod: 2000,
});
const connection = document.getElementById('connection');
client.on('connect', () => {
  connection.textContent = `connected to ${broker}`;
  client.subscribe(`${prefix}/+/#`);
});
client.on('reconnect', () => { connection.textContent = `reconnecting to ${broker}…`; });
client.on('error', (e) => { connection.textContent = `${broker}: ${e.message}`; });
client.on('message', (topic, payload) => {
  if (!topic.startsWith(prefix + '/')) return;
  const [name, field, ...rest] = topic.slice(prefix.length + 1).split('/');
  if (!name || !field || rest.length) return;
  update(robotNamed(name), field, payload.toString());
});

function robotNamed(name) {
  let r = robots.get(name);
  if (r) return r;
  r = makeCard(name, colours[robots.size % colours.length]);
  robots.set(name, r);
  const cards = [...document.querySelectorAll('.robot')];
  const after = cards.find((c) => c.dataset.robot > name);
  document.getElementById('fleet').insertBefore(r.card, after || null);
  return r;
}

function element(tag, attributes, text) {
  const e = document.createElement(tag);
  Object.entries(attributes || {}).forEach(([k, v]) => e.setAttribute(k, v));
  if (text !== undefined) e.textContent = text;
  return e;
}

function makeCard(name, colour) {
  const card = element('section', {class: 'robot', 'data-robot': name, 'data-points': '0'});
  const title = element('h2', {}, name);
  const online = element('span', {class: 'online'}, '…');
  title.append(online);
  const canvas = element('canvas', {width: 240, height: 240});
  const fields = {};
  const list = element('dl');
  for (const [key, label] of [['state', 'state'], ['mode', 'mode'], ['battery', 'battery'],
                              ['behaviour', 'in control'], ['action', 'action']]) {
    list.append(element('dt', {}, label));
    fields[key] = element('dd', {'data-field': key}, '–');
    list.append(fields[key]);
  }
  const buttons = element('div');
  const result = element('div', {class: 'result'});
  const r = {name, colour, card, canvas, fields, online, result, path: [], pose: null,
             origin: null, asked: new Map()};
  for (const [label, word] of commands) {
    const b = element('button', {type: 'button', 'data-command': word}, label);
    b.addEventListener('click', () => send(r, word));
    buttons.append(b);
  }
  card.append(title, canvas, list, buttons, result);
  return r;
}

function send(r, word) {
  const id = `map-${nextId++}`;
  r.asked.set(id, word);
  r.result.textContent = `${word}: sent`;
  client.publish(`${prefix}/${r.name}/command`, JSON.stringify({id, command: word}));
}

function update(r, field, text) {
  switch (field) {
    case 'availability':
      r.online.textContent = text;
      r.card.dataset.availability = text;
      break;
    case 'state':
      r.fields.state.textContent = parsed(text)?.state ?? '?';
      break;
    case 'mode':
      r.fields.mode.textContent = text;
      r.card.dataset.mode = text;
      break;
    case 'behaviour':
    case 'action':
      r.fields[field].textContent = text;
      break;
    case 'battery': {
      const b = parsed(text);
      r.fields.battery.textContent =
        Number.isFinite(b?.percent) ? `${b.percent.toFixed(0)}%` : '?';
      break;
    }
    case 'pose':
      addPose(r, parsed(text));
      break;
    case 'result': {
      const res = parsed(text);
      if (!res || !r.asked.has(res.id)) break;
      r.result.textContent = `${res.command}: ${res.ok ? 'done, mode ' + res.mode : res.error}`;
      r.asked.delete(res.id);
      break;
    }
  }
}

function parsed(text) {
  try { return JSON.parse(text); } catch (e) { return null; }
}

function addPose(r, pose) {
  if (!pose || !Number.isFinite(pose.x_mm) || !Number.isFinite(pose.y_mm)) return;
  if (pose.origin !== r.origin) {  // a new frame (the dock became the origin): a new path
    r.origin = pose.origin;
    r.path = [];
  }
  const last = r.path[r.path.length - 1];
  if (!last || Math.hypot(pose.x_mm - last.x, pose.y_mm - last.y) >= minStepMm) {
    r.path.push({x: pose.x_mm, y: pose.y_mm});
    if (r.path.length > maxPoints) r.path.shift();
  }
  r.pose = pose;
  r.card.dataset.points = String(r.path.length);
  draw(r);
}

// The path fitted into the canvas at one scale for both axes, x to the right and y up.
function draw(r) {
  const ctx = r.canvas.getContext('2d');
  const w = r.canvas.width, h = r.canvas.height, margin = 14;
  ctx.clearRect(0, 0, w, h);
  if (!r.path.length) return;
  const xs = r.path.map((p) => p.x), ys = r.path.map((p) => p.y);
  const span = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys),
                        minSpanMm);
  const scale = (Math.min(w, h) - 2 * margin) / span;
  const cx = (Math.max(...xs) + Math.min(...xs)) / 2, cy = (Math.max(...ys) + Math.min(...ys)) / 2;
  const px = (x) => w / 2 + (x - cx) * scale, py = (y) => h / 2 - (y - cy) * scale;
  // The scale (px per mm) and where the robot is drawn, for the test's pixel count.
  r.card.dataset.scale = String(scale);
  r.card.dataset.robotPx = `${px(r.pose.x_mm)},${py(r.pose.y_mm)}`;
  ctx.strokeStyle = r.colour;
  ctx.lineWidth = 2;
  ctx.beginPath();
  r.path.forEach((p, i) => (i ? ctx.lineTo(px(p.x), py(p.y)) : ctx.moveTo(px(p.x), py(p.y))));
  ctx.stroke();
  if (r.origin === 'dock') {  // the dock is the origin once the robot has docked
    ctx.fillStyle = '#333';
    ctx.fillRect(px(0) - 4, py(0) - 4, 8, 8);
  }
  const p = r.pose, heading = (p.heading_deg || 0) * Math.PI / 180;
  ctx.fillStyle = r.colour;
  ctx.beginPath();
  ctx.arc(px(p.x_mm), py(p.y_mm), Math.max(4, robotRadiusMm * scale), 0, 2 * Math.PI);
  ctx.fill();
  ctx.strokeStyle = '#fff';
  ctx.beginPath();
  ctx.moveTo(px(p.x_mm), py(p.y_mm));
  ctx.lineTo(px(p.x_mm) + 10 * Math.cos(heading), py(p.y_mm) - 10 * Math.sin(heading));
  ctx.stroke();
}
