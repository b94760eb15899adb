# The shipped behaviours: one shared object each, built against the SDK (api/) only.
include(GNUInstallDirs)

function(behave_plugin name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  target_link_libraries(${name} PRIVATE behave::sdk)
  behave_warnings(${name})
  install(TARGETS ${name} LIBRARY DESTINATION ${BEHAVE_PLUGIN_INSTALL_DIR})
endfunction()

behave_plugin(obstacle_avoidance obstacle_avoidance/obstacle_avoidance.cpp)
behave_plugin(wall_following wall_following/wall_following.cpp)
behave_plugin(docking docking/docking.cpp docking/lineup.cpp)
