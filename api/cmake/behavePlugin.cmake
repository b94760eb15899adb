# behave_add_plugin(<name> <sources>...): a behaviour plugin as behaved loads it, <name>.so
# with no "lib" prefix, exporting nothing but its descriptor (BEHAVE_PLUGIN does that).
function(behave_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${name} PRIVATE behave::sdk)
endfunction()
