# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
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
install(FILES PROTOCOL.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/behave-dev COMPONENT dev)
# The protocol's JSON Schema, for clients in any language to validate against.
install(FILES schema/protocol.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/behave/schema
        COMPONENT dev)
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
              cmake/behavePlugin.cmake cmake/plugin.map
        DESTINATION ${BEHAVE_CMAKE_INSTALL_DIR} COMPONENT dev)

# pkg-config: written at install time with the prefix it is installed under (/usr for the
# .deb), so --cflags gives -I/usr/include, not a path through share/pkgconfig/../... Local
# plugins go to local_plugindir: under /usr that is /usr/local/lib/behave/plugins, which
# behaved searches first, so the package's own directory stays the package's.
set(BEHAVE_PC_PREFIX "@BEHAVE_PC_PREFIX@")
set(BEHAVE_PC_LOCAL_PLUGINDIR "@BEHAVE_PC_LOCAL_PLUGINDIR@")
configure_file(cmake/behave.pc.in ${CMAKE_CURRENT_BINARY_DIR}/behave.pc.in @ONLY)
install(CODE "
  set(BEHAVE_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(BEHAVE_PC_LOCAL_PLUGINDIR \"\${CMAKE_INSTALL_PREFIX}/${BEHAVE_PLUGIN_INSTALL_DIR}\")
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(BEHAVE_PC_LOCAL_PLUGINDIR /usr/local/${BEHAVE_PLUGIN_INSTALL_DIR})
  endif()
  configure_file(${CMAKE_CURRENT_BINARY_DIR}/behave.pc.in ${CMAKE_CURRENT_BINARY_DIR}/behave.pc @ONLY)
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/pkgconfig\"
       TYPE FILE FILES ${CMAKE_CURRENT_BINARY_DIR}/behave.pc)" COMPONENT dev)
