find_package(GTest REQUIRED)

add_subdirectory(plugins)

include(GoogleTest)

# One executable per part; every TEST is its own ctest entry.
function(behave_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  behave_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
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

add_subdirectory(integration)

# behavectl's man page and bash completion are installed with it.
add_test(NAME Install.BehavectlManPageAndCompletion
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/install-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
