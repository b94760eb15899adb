# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
cmake_minimum_required(VERSION 3.25)
project(behave VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BEHAVE_BUILD_TESTS "Build the unit and integration tests" ON)
option(BEHAVE_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(BEHAVE_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(BEHAVE_SANITIZE "Build everything with address and undefined sanitizers" OFF)
option(BEHAVE_SANITIZE_THREAD "Build everything with ThreadSanitizer" OFF)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

include(GNUInstallDirs)
# Everything but the SDK is the daemon package; api/ puts the SDK in "dev".
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME daemon)
# Install directories, relative to the prefix: behaved finds its plugins and config from
# where its own binary is, so an install works wherever it is unpacked (a .deb, a scratch
# prefix in the tests, /usr/local).
set(BEHAVE_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/behave/plugins)
set(BEHAVE_WORLD_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/behave/worlds)
file(STRINGS api/include/behave/version.hpp abi_line REGEX "sdk_abi_version = [0-9]+")
string(REGEX REPLACE ".*= ([0-9]+).*" "\\1" BEHAVE_SDK_ABI_VERSION "${abi_line}")

# Where the test plugins (.so files the tests and benchmarks load) are built.
set(BEHAVE_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test-plugins)

add_subdirectory(api)
add_subdirectory(oi)
add_subdirectory(toml)
add_subdirectory(daemon)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(mqtt)
add_subdirectory(web)
add_subdirectory(plugins)
add_subdirectory(config)
add_subdirectory(systemd)
add_subdirectory(python)
include(cmake/Packaging.cmake)

if(BEHAVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BEHAVE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(BEHAVE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
