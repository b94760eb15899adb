# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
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
foreach(fault null_create:1 throwing_create:2 throwing_static:3)
  string(REPLACE ":" ";" parts ${fault})
  list(GET parts 0 fault_name)
  list(GET parts 1 fault_number)
  behave_test_plugin(test_${fault_name} bad_entry.cpp)
  target_compile_definitions(test_${fault_name} PRIVATE BAD_ENTRY=${fault_number})
endforeach()
foreach(version 1 2)
  behave_test_plugin(test_versioned_${version} versioned.cpp)
  target_compile_definitions(test_versioned_${version} PRIVATE BEHAVE_TEST_VERSION=${version})
endforeach()
