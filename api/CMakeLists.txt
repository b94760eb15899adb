# The plugin SDK: header-only types shared by every part of behave.
add_library(behave_sdk INTERFACE)
add_library(behave::sdk ALIAS behave_sdk)
target_include_directories(behave_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(behave_sdk INTERFACE cxx_std_20)
