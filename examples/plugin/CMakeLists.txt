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

# BEHAVE_LOCAL_PLUGIN_DIR is where behaved finds your plugins by name: /usr/local/lib/behave/
# plugins for the packaged behaved (searched before the package's own directory).
install(TARGETS cruise LIBRARY DESTINATION ${BEHAVE_LOCAL_PLUGIN_DIR})
