# The plugin SDK: header-only types shared by every part of behave, and the only thing a
# behaviour plugin builds against. Installed as the CMake package `behave` (behave::sdk) and
# the pkg-config module `behave`.
include(CMakePackageConfigHelpers)

add_library(behave_sdk INTERFACE)
add_library(behave::sdk ALIAS behave_sdk)
set_target_properties(behave_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(behave_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(behave_sdk INTERFACE cxx_std_20)

# Header-only, so the package files are architecture-independent (share/).
set(BEHAVE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/cmake/behave)
install(TARGETS behave_sdk EXPORT behaveTargets COMPONENT dev)
install(DIRECTORY include/behave DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
install(FILES PROTOCOL.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT dev)
install(EXPORT behaveTargets NAMESPACE behave:: DESTINATION ${BEHAVE_CMAKE_INSTALL_DIR}
        COMPONENT dev)

configure_package_config_file(cmake/behaveConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/behaveConfig.cmake
  INSTALL_DESTINATION ${BEHAVE_CMAKE_INSTALL_DIR}
  PATH_VARS BEHAVE_PLUGIN_INSTALL_DIR)
# The SDK's version is its ABI: a plugin built against another major version will not load.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/behaveConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/behaveConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/behaveConfigVersion.cmake
              cmake/behavePlugin.cmake
        DESTINATION ${BEHAVE_CMAKE_INSTALL_DIR} COMPONENT dev)

# pkg-config: paths relative to ${prefix}, so the file is right wherever the tree is unpacked.
configure_file(cmake/behave.pc.in ${CMAKE_CURRENT_BINARY_DIR}/behave.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/behave.pc
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig COMPONENT dev)
