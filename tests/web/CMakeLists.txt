# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The live map in Debian's headless chromium, against scripts/fleet with three robots.
find_program(BEHAVE_PYTHON3_WEB python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
foreach(test
    test_map.MapTest.test_1_every_robot_is_drawn_with_its_path_state_battery_and_behaviour
    test_map.MapTest.test_2_clicking_stop_puts_that_robot_and_only_it_in_idle)
  string(REGEX REPLACE "^test_[a-z_]+\\.MapTest\\.test_[0-9]_" "" name ${test})
  add_test(NAME Web.Map.${name}
           COMMAND ${BEHAVE_PYTHON3_WEB} -W error::ResourceWarning -m unittest -v ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # RUN_SERIAL: three daemons, three simulators and a browser would otherwise share the two
  # cores with the tests that compare timing.
  set_tests_properties(Web.Map.${name} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
    ENVIRONMENT "BEHAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR};BEHAVE_BUILD_DIR=${CMAKE_BINARY_DIR};BEHAVE_SHOT_DIR=${CMAKE_BINARY_DIR}/Testing;PYTHONDONTWRITEBYTECODE=1")
endforeach()
