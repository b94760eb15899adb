# An out-of-tree behaviour plugin, built against the installed behave SDK only:
#   cmake -S . -B build [-DCMAKE_PREFIX_PATH=<where behave is installed>]
#   cmake --build build && cmake --install build     # into behaved's plugin directory
cmake_minimum_required(VERSION 3.16)
project(cruise_plugin LANGUAGES CXX)

find_package(behave 0.1 REQUIRED)

behave_add_plugin(cruise cruise.cpp)
target_compile_options(cruise PRIVATE -Wall -Wextra -Wpedantic -Werror)

# BEHAVE_PLUGIN_DIR is where that behaved install finds plugins by name.
install(TARGETS cruise LIBRARY DESTINATION ${BEHAVE_PLUGIN_DIR})
