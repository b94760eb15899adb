# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
add_subdirectory(core)

find_package(Boost 1.74 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
include(GNUInstallDirs)


# The daemon's I/O side: serial link, control thread, signals, notify. Only main.cpp and the
# tests include it.
# The allocator hooks (operator new/delete replaced): an OBJECT library, so that linking it
# always brings the replacement in. behaved and behave-sim's runner use it.
add_library(behave_alloc OBJECT alloc/src/held_bytes.cpp)
add_library(behave::alloc ALIAS behave_alloc)
target_include_directories(behave_alloc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/alloc/include)
behave_warnings(behave_alloc)

add_library(behave_io STATIC
  io/src/api_server.cpp
  io/src/control_api.cpp
  io/src/control_loop.cpp
  io/src/daemon.cpp
  io/src/device_claim.cpp
  io/src/device_watch.cpp
  io/src/event_log.cpp
  io/src/fatal_signals.cpp
  io/src/frame_signal.cpp
  io/src/housekeeping.cpp
  io/src/latency_timer.cpp
  io/src/supervisor.cpp
  io/src/memory_lock.cpp
  io/src/thread.cpp
  io/src/reload_worker.cpp
  io/src/robot_wire.cpp
  io/src/log.cpp
  io/src/notify.cpp
  io/src/recorder.cpp
  io/src/serial_link.cpp
  io/src/status_json.cpp)
target_include_directories(behave_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io/include)
target_link_libraries(behave_io PUBLIC behave::core behave::alloc Boost::headers spdlog::spdlog
                                        Threads::Threads)
target_compile_definitions(behave_io PRIVATE BEHAVE_VERSION="${PROJECT_VERSION}")
behave_warnings(behave_io)

add_executable(behaved main.cpp)
target_link_libraries(behaved PRIVATE behave_io CLI11::CLI11)
target_compile_definitions(behaved PRIVATE BEHAVE_VERSION="${PROJECT_VERSION}")
behave_warnings(behaved)
install(TARGETS behaved RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

include(${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake)
behave_man_page(behaved 8 "behaviour-based control daemon for the iRobot Create 2"
                INCLUDE ${PROJECT_SOURCE_DIR}/docs/man/behaved.h2m)

# behaved.toml(5): from the parser's own key list (behave_config_keys) and the shipped
# config's defaults and comments; the generator fails the build if the two disagree.
add_executable(behave_config_keys config_keys_main.cpp)
target_link_libraries(behave_config_keys PRIVATE behave::config)
behave_warnings(behave_config_keys)
find_program(PYTHON3 python3 REQUIRED)
set(config_page ${CMAKE_CURRENT_BINARY_DIR}/behaved.toml.5)
add_custom_command(OUTPUT ${config_page} ${config_page}.gz
  COMMAND behave_config_keys > ${CMAKE_CURRENT_BINARY_DIR}/config-keys.tsv
  COMMAND ${PYTHON3} ${PROJECT_SOURCE_DIR}/docs/man/behaved.toml.py
          ${PROJECT_SOURCE_DIR}/config/behaved.toml ${CMAKE_CURRENT_BINARY_DIR}/config-keys.tsv
          ${PROJECT_VERSION} ${config_page}
  COMMAND ${GZIP} -9n -c ${config_page} > ${config_page}.gz
  DEPENDS behave_config_keys ${PROJECT_SOURCE_DIR}/docs/man/behaved.toml.py
          ${PROJECT_SOURCE_DIR}/config/behaved.toml
  COMMENT "Generating behaved.toml(5)")
add_custom_target(behaved_toml_man ALL DEPENDS ${config_page}.gz)
install(FILES ${config_page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man5)
