# Real .so files that the plugin host's tests load through the real loader.
function(behave_test_plugin name source)
  add_library(${name} MODULE ${source})
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins)
  target_link_libraries(${name} PRIVATE behave::sdk)
  behave_warnings(${name})
endfunction()

behave_test_plugin(test_scripted scripted.cpp)
behave_test_plugin(test_wrong_abi wrong_abi.cpp)
behave_test_plugin(test_no_entry no_entry.cpp)
behave_test_plugin(test_hostile hostile.cpp)
