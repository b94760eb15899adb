find_package(tomlplusplus REQUIRED)

# TOML reading with file:line:column errors, shared by the daemon's config and the worlds.
add_library(behave_core_config STATIC src/toml_fields.cpp)
add_library(behave::core_config ALIAS behave_core_config)
target_include_directories(behave_core_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(behave_core_config PUBLIC behave::sdk tomlplusplus::tomlplusplus)
behave_warnings(behave_core_config)
