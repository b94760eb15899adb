# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# behave-mqtt: a separate daemon bridging behaved's socket API to an MQTT broker. It uses
# only the socket API, never the daemon's core.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
include(GNUInstallDirs)

# The pure part (config, topics, payloads, commands), unit-tested on its own.
add_library(behave_mqtt_messages STATIC src/bridge_config.cpp src/messages.cpp)
add_library(behave::mqtt_messages ALIAS behave_mqtt_messages)
target_include_directories(behave_mqtt_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(behave_mqtt_messages PUBLIC behave::sdk behave::toml
                                                  nlohmann_json::nlohmann_json)
behave_warnings(behave_mqtt_messages)

add_executable(behave-mqtt src/main.cpp src/bridge.cpp src/broker.cpp src/behaved_link.cpp)
target_link_libraries(behave-mqtt PRIVATE behave::mqtt_messages PkgConfig::MOSQUITTO CLI11::CLI11)
target_compile_definitions(behave-mqtt PRIVATE BEHAVE_VERSION="${PROJECT_VERSION}")
behave_warnings(behave-mqtt)

install(TARGETS behave-mqtt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

include(${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake)
behave_man_page(behave-mqtt 8 "bridge from behaved to an MQTT broker, with Home Assistant discovery"
                INCLUDE ${PROJECT_SOURCE_DIR}/docs/man/behave-mqtt.h2m)
