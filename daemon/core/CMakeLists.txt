find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

# TOML reading with file:line:column errors, shared by the daemon's config and the worlds.
add_library(behave_core_config STATIC src/toml_fields.cpp)
add_library(behave::core_config ALIAS behave_core_config)
target_include_directories(behave_core_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(behave_core_config PUBLIC behave::sdk tomlplusplus::tomlplusplus)
behave_warnings(behave_core_config)

# The control core: pure, clock injected. No threads, sockets or serial ports in here.
add_library(behave_core STATIC
  src/api_request.cpp
  src/behaviour_set.cpp
  src/config.cpp
  src/controller.cpp
  src/guarded_behaviour.cpp
  src/install_layout.cpp
  src/mode_manager.cpp
  src/plugin_loader.cpp)
add_library(behave::core ALIAS behave_core)
target_link_libraries(behave_core PUBLIC behave_core_config behave::oi nlohmann_json::nlohmann_json
                                          ${CMAKE_DL_LIBS})
behave_warnings(behave_core)
# Where the binaries find their plugins, config and worlds (install_layout.cpp).
set_source_files_properties(src/install_layout.cpp PROPERTIES COMPILE_DEFINITIONS
  "BEHAVE_BUILD_ROOT=\"${CMAKE_BINARY_DIR}\";BEHAVE_PLUGIN_SUBDIR=\"${BEHAVE_PLUGIN_INSTALL_DIR}\"")
