# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
find_package(GTest REQUIRED)

add_subdirectory(plugins)

include(GoogleTest)

# One executable per part; every TEST is its own ctest entry. RUN_SERIAL: nothing else runs
# beside its tests (a test whose subject is timing on the real pty, not a timed assertion).
function(behave_unit_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "RUN_SERIAL" "" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  behave_warnings(${name})
  if(arg_RUN_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
  endif()
endfunction()

add_subdirectory(unit)

# Helpers for integration tests: child processes, pty clients, scratch directories.
add_library(behave_test_support STATIC support/process.cpp)
target_include_directories(behave_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
behave_warnings(behave_test_support)

# Integration tests run the real binaries; they may take a few seconds each.
function(behave_integration_test name)
  behave_unit_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE behave_test_support)
  target_compile_definitions(${name} PRIVATE
    BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BEHAVE_SIM_BIN="$<TARGET_FILE:behave-sim>")
  add_dependencies(${name} behave-sim)
endfunction()

# The scratch prefix the install tests install into (see the end of this file).
set(BEHAVE_TEST_PREFIX ${CMAKE_BINARY_DIR}/install-test)
add_subdirectory(integration)
add_subdirectory(python)
if(BEHAVE_BUILD_WEB_MAP)
  add_subdirectory(web)
endif()

# Install, package and out-of-tree SDK tests. The install into a scratch prefix is a fixture:
# the example plugin builds against it, and the installed daemon loads that plugin by name.
set(packaging ${CMAKE_CURRENT_SOURCE_DIR}/packaging)
add_test(NAME Install.EveryFileInItsPlaceAndTheDaemonFindsThem
         COMMAND bash ${packaging}/install_test.sh ${CMAKE_BINARY_DIR} ${BEHAVE_TEST_PREFIX})
add_test(NAME Sdk.TheExamplePluginBuildsAgainstTheInstalledSdk
         COMMAND bash ${packaging}/example_plugin_test.sh ${PROJECT_SOURCE_DIR}
                 ${BEHAVE_TEST_PREFIX} ${CMAKE_BINARY_DIR}/example-plugin-test)
add_test(NAME Package.DebsUnpackWithEveryFileAndWorkingMaintainerScripts
         COMMAND bash ${packaging}/package_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/package-test)
add_test(NAME Systemd.UnitVerifiesAndExposureIsAtMostTwo
         COMMAND bash ${packaging}/systemd_test.sh ${CMAKE_BINARY_DIR}/systemd/behaved.service
                 ${PROJECT_SOURCE_DIR})
add_test(NAME Systemd.TheMqttUnitVerifiesRunsAsBehavedAndExposureIsAtMostTwo
         COMMAND bash ${packaging}/mqtt_unit_test.sh
                 ${CMAKE_BINARY_DIR}/systemd/behave-mqtt.service)
set_tests_properties(Install.EveryFileInItsPlaceAndTheDaemonFindsThem PROPERTIES
                     FIXTURES_SETUP installed RESOURCE_LOCK install_prefix)
set_tests_properties(Sdk.TheExamplePluginBuildsAgainstTheInstalledSdk PROPERTIES
                     FIXTURES_REQUIRED installed FIXTURES_SETUP example_plugin
                     RESOURCE_LOCK install_prefix)
