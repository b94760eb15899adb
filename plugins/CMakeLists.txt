# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The shipped behaviours: one shared object each, built against the SDK (api/) only.
include(GNUInstallDirs)
set(BEHAVE_PLUGIN_MAP ${PROJECT_SOURCE_DIR}/api/cmake/plugin.map)

function(behave_plugin name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  # Only the descriptor is exported, as behave_add_plugin() does for plugins out of tree.
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${BEHAVE_PLUGIN_MAP})
  target_link_options(${name} PRIVATE "LINKER:--version-script=${BEHAVE_PLUGIN_MAP}")
  target_link_libraries(${name} PRIVATE behave::sdk)
  behave_warnings(${name})
  install(TARGETS ${name} LIBRARY DESTINATION ${BEHAVE_PLUGIN_INSTALL_DIR})
endfunction()

behave_plugin(obstacle_avoidance obstacle_avoidance/obstacle_avoidance.cpp)
behave_plugin(wall_following wall_following/wall_following.cpp)
behave_plugin(docking docking/docking.cpp docking/lineup.cpp docking/sweep_record.cpp)
