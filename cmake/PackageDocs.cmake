# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# What Debian policy wants in each package's /usr/share/doc/<package>: the machine-readable
# copyright file and the changelog, gzipped (-n: no timestamp, so builds are reproducible).
set(BEHAVE_MAINTAINER "behave maintainers <maintainers@users.noreply.behave.example>"
    CACHE STRING "the packages' Maintainer, and the changelog's signature")
find_program(GZIP gzip REQUIRED)
set(debian ${PROJECT_SOURCE_DIR}/packaging/debian)
configure_file(${debian}/copyright.in ${CMAKE_BINARY_DIR}/debian/copyright @ONLY)
configure_file(${debian}/changelog.in ${CMAKE_BINARY_DIR}/debian/changelog @ONLY)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/debian/changelog.gz
  COMMAND ${GZIP} -9n -c ${CMAKE_BINARY_DIR}/debian/changelog > ${CMAKE_BINARY_DIR}/debian/changelog.gz
  DEPENDS ${CMAKE_BINARY_DIR}/debian/changelog)
add_custom_target(debian_changelog ALL DEPENDS ${CMAKE_BINARY_DIR}/debian/changelog.gz)
foreach(pair daemon:behave dev:behave-dev python:python3-behave)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 component)
  list(GET pair 1 package)
  install(FILES ${CMAKE_BINARY_DIR}/debian/copyright ${CMAKE_BINARY_DIR}/debian/changelog.gz
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${package} COMPONENT ${component})
endforeach()
