# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# TOML reading with file:line:column errors, shared by behaved's config and the simulator's
# worlds (so the simulator does not depend on the daemon for it).
find_package(tomlplusplus REQUIRED)
add_library(behave_toml STATIC src/toml_fields.cpp)
add_library(behave::toml ALIAS behave_toml)
target_include_directories(behave_toml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(behave_toml PUBLIC behave::sdk tomlplusplus::tomlplusplus)
behave_warnings(behave_toml)
