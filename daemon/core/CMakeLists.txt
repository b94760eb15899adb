# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The control core, pure and clock injected: no threads, sockets or serial ports in here.
# Its folders say what it holds.
find_package(nlohmann_json 3.11 REQUIRED)

# tick/: one control tick (controller, arbiter, guard, modes, requests, statistics).
add_library(behave_tick STATIC
  tick/src/controller.cpp
  tick/src/decision_text.cpp
  tick/src/dock_pose.cpp
  tick/src/guarded_behaviour.cpp
  tick/src/loaded_plugin.cpp
  tick/src/mode_manager.cpp
  tick/src/safety_filter.cpp)
add_library(behave::tick ALIAS behave_tick)
target_include_directories(behave_tick PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tick/include)
target_link_libraries(behave_tick PUBLIC behave::sdk behave::oi)
behave_warnings(behave_tick)

# config/: behaved's TOML config and the socket API's request lines, parsed and checked.
add_library(behave_config STATIC
  config/src/api_request.cpp
  config/src/config.cpp)
add_library(behave::config ALIAS behave_config)
target_include_directories(behave_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/config/include)
target_link_libraries(behave_config PUBLIC behave::tick behave::toml behave::oi
                                            nlohmann_json::nlohmann_json)
behave_warnings(behave_config)

# host/: the plugin host: dlopen, the configured behaviour set, install paths.
add_library(behave_host STATIC
  host/src/behaviour_set.cpp
  host/src/install_layout.cpp
  host/src/plugin_loader.cpp
  host/src/plugin_preflight.cpp
  host/src/quarantine_store.cpp)
add_library(behave::host ALIAS behave_host)
target_include_directories(behave_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host/include)
target_link_libraries(behave_host PUBLIC behave::tick behave::config nlohmann_json::nlohmann_json
                                          ${CMAKE_DL_LIBS})
behave_warnings(behave_host)
# Where the binaries find their plugins, config and worlds (install_layout.cpp).
set_source_files_properties(host/src/install_layout.cpp PROPERTIES COMPILE_DEFINITIONS
  "BEHAVE_BUILD_ROOT=\"${CMAKE_BINARY_DIR}\";BEHAVE_PLUGIN_SUBDIR=\"${BEHAVE_PLUGIN_INSTALL_DIR}\"")

# The whole core, for the daemon, the runner and the tests.
add_library(behave_core INTERFACE)
add_library(behave::core ALIAS behave_core)
target_link_libraries(behave_core INTERFACE behave::tick behave::config behave::host)
