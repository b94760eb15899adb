# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# An out-of-tree behaviour plugin, built against the installed behave SDK only:
#   cmake -S . -B build [-DCMAKE_PREFIX_PATH=<where behave is installed>]
#   cmake --build build && cmake --install build     # into behaved's plugin directory
cmake_minimum_required(VERSION 3.16)
project(cruise_plugin LANGUAGES CXX)

find_package(behave 0.1 REQUIRED)

behave_add_plugin(cruise cruise.cpp)
target_compile_options(cruise PRIVATE -Wall -Wextra -Wpedantic -Werror)

# Its own unit test: the plugin's source and the SDK's helper (behave/testing.hpp), no robot.
include(CTest)
if(BUILD_TESTING)
  add_executable(cruise_test cruise_test.cpp cruise.cpp)
  target_link_libraries(cruise_test PRIVATE behave::sdk)
  target_compile_options(cruise_test PRIVATE -Wall -Wextra -Wpedantic -Werror)
  add_test(NAME cruise_test COMMAND cruise_test)
endif()

# BEHAVE_LOCAL_PLUGIN_DIR is where behaved finds your plugins by name: /usr/local/lib/behave/
# plugins for the packaged behaved (searched before the package's own directory).
install(TARGETS cruise LIBRARY DESTINATION ${BEHAVE_LOCAL_PLUGIN_DIR})
