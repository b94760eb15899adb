# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
find_package(nlohmann_json 3.11 REQUIRED)
behave_integration_test(integration_sim sim_serve_test.cpp sim_run_test.cpp)
target_link_libraries(integration_sim PRIVATE behave::oi nlohmann_json::nlohmann_json)
target_compile_definitions(integration_sim PRIVATE
  BEHAVE_SHIPPED_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
add_dependencies(integration_sim docking obstacle_avoidance wall_following)

behave_integration_test(integration_daemon daemon_test.cpp supervisor_test.cpp reload_test.cpp)
target_link_libraries(integration_daemon PRIVATE behave::oi nlohmann_json::nlohmann_json)
target_compile_definitions(integration_daemon PRIVATE
  BEHAVE_DAEMON_BIN="$<TARGET_FILE:behaved>"
  BEHAVE_SHIPPED_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins"
  BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
add_dependencies(integration_daemon behaved docking obstacle_avoidance wall_following test_scripted test_wrong_abi test_hostile test_null_create
                 test_throwing_create test_throwing_static test_versioned_1 test_versioned_2)

behave_integration_test(integration_api api_test.cpp behavectl_test.cpp)
# The replays compare behaved's decisions on a pty with the lockstep run's frame by frame: a
# frame behaved's control thread passes over on a loaded machine ends the comparison, so
# nothing else runs beside them.
behave_integration_test(integration_replay replay_test.cpp RUN_SERIAL)
find_package(nlohmann_json 3.11 REQUIRED)
foreach(target integration_api integration_replay)
  target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json behave::oi)
  target_compile_definitions(${target} PRIVATE
    BEHAVE_DAEMON_BIN="$<TARGET_FILE:behaved>"
    BEHAVE_CTL_BIN="$<TARGET_FILE:behavectl>"
    BEHAVE_SHIPPED_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins"
    BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
  add_dependencies(${target} behaved behavectl test_scripted docking obstacle_avoidance
                   wall_following)
endforeach()

# The installed behaved loads the out-of-tree example plugin by name (needs the fixtures of
# tests/CMakeLists.txt: the scratch install and the example built against it).
add_executable(integration_sdk sdk_test.cpp)
target_link_libraries(integration_sdk PRIVATE GTest::gtest_main GTest::gmock behave_test_support)
behave_warnings(integration_sdk)
target_compile_definitions(integration_sdk PRIVATE
  BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BEHAVE_SIM_BIN="$<TARGET_FILE:behave-sim>"
  BEHAVE_DAEMON_BIN="${BEHAVE_TEST_PREFIX}/bin/behaved"
  BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PREFIX}/${BEHAVE_PLUGIN_INSTALL_DIR}"
  BEHAVE_INSTALLED_PLUGIN_DIR="${BEHAVE_TEST_PREFIX}/${BEHAVE_PLUGIN_INSTALL_DIR}")
add_dependencies(integration_sdk behaved behave-sim docking obstacle_avoidance wall_following)
gtest_discover_tests(integration_sdk DISCOVERY_TIMEOUT 30
                     # One fixture: a list would be split by gtest_discover_tests into two
                     # properties. The example's build itself requires the install.
                     PROPERTIES FIXTURES_REQUIRED example_plugin
                                RESOURCE_LOCK install_prefix)

# behave-mqtt against a real mosquitto (started by each test) and the real behaved.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
behave_integration_test(integration_mqtt mqtt_test.cpp)
target_link_libraries(integration_mqtt PRIVATE nlohmann_json::nlohmann_json behave::oi
                                               PkgConfig::MOSQUITTO)
target_compile_definitions(integration_mqtt PRIVATE
  BEHAVE_DAEMON_BIN="$<TARGET_FILE:behaved>"
  BEHAVE_MQTT_BIN="$<TARGET_FILE:behave-mqtt>"
  BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
add_dependencies(integration_mqtt behaved behave-mqtt test_scripted)

# scripts/fleet as a user runs it: real broker, simulators, daemons and bridges.
add_test(NAME Fleet.ThreeRobotsOnOneBrokerTakeACommandAndAllStopCleanly
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fleet_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
set_tests_properties(Fleet.ThreeRobotsOnOneBrokerTakeACommandAndAllStopCleanly PROPERTIES
                     TIMEOUT 180)
add_test(NAME Fleet.CtrlCStopsEveryPartAndEachRobot
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fleet_ctrl_c_test.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Fleet.CtrlCStopsEveryPartAndEachRobot PROPERTIES TIMEOUT 180)
