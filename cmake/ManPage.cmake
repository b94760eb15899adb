# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# behave_man_page(<target> <section> <description> [INCLUDE <file>] [HELP_OPTION <opt>]): a
# man page generated from the built program's --help (or <opt>, e.g. --help-all for every
# subcommand) and --version by help2man, with the sections of the help2man include file
# (FILES, SIGNALS, EXIT STATUS, ...), installed gzipped (Debian policy) in man<section>. The plain page stays in the build tree for `man -l`. Skipped
# when help2man is absent.
find_program(HELP2MAN help2man)
find_program(GZIP gzip REQUIRED)
function(behave_man_page target section description)
  if(NOT HELP2MAN)
    return()
  endif()
  set(page ${CMAKE_CURRENT_BINARY_DIR}/${target}.${section})
  cmake_parse_arguments(PARSE_ARGV 3 page "" "INCLUDE;HELP_OPTION" "")
  set(extra_args)
  set(include_file)
  if(page_INCLUDE)
    get_filename_component(include_file ${page_INCLUDE} ABSOLUTE)
    list(APPEND extra_args --include ${include_file})
  endif()
  if(page_HELP_OPTION)
    list(APPEND extra_args --help-option=${page_HELP_OPTION})
  endif()
  add_custom_command(OUTPUT ${page} ${page}.gz
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section ${section}
            --name ${description} ${extra_args} --output ${page} $<TARGET_FILE:${target}>
    COMMAND ${GZIP} -9n -c ${page} > ${page}.gz
    DEPENDS ${target} ${include_file}
    COMMENT "Generating the ${target} man page")
  add_custom_target(${target}_man ALL DEPENDS ${page}.gz)
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man${section})
endfunction()
