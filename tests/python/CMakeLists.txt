# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The Python client (python/behave) and the protocol's JSON Schema, against the real daemon
# on the simulator's pty, with Debian's python3 (the one python3-behave is installed for).
find_program(BEHAVE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT BEHAVE_PYTHON3)
  find_program(BEHAVE_PYTHON3 python3 REQUIRED)
endif()
set(python_env
  BEHAVE_SIM_BIN=$<TARGET_FILE:behave-sim>
  BEHAVE_DAEMON_BIN=$<TARGET_FILE:behaved>
  BEHAVE_CTL_BIN=$<TARGET_FILE:behavectl>
  BEHAVE_MQTT_BIN=$<TARGET_FILE:behave-mqtt>
  BEHAVE_PLUGIN_DIR=${CMAKE_BINARY_DIR}/plugins
  BEHAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}
  PYTHONDONTWRITEBYTECODE=1)
# Each test method is its own ctest entry, named Python.<class>.<method>.
foreach(test
    test_client.ClientTest.test_connect_reads_the_version_and_status
    test_client.ClientTest.test_mode_enable_disable_and_reload_return_the_state_that_resulted
    test_client.ClientTest.test_errors_are_exceptions_with_the_daemons_message
    test_client.ClientTest.test_drive_in_manual_mode_moves_the_robot_and_watch_shows_it
    test_client.ClientTest.test_watch_yields_the_events_of_a_change
    test_client.ConnectTest.test_a_missing_socket_names_the_path_tried
    test_client.ReplayTest.test_the_client_reads_a_replayed_robot
    test_client.ExampleTest.test_drive_square_closes_its_square
    test_schema.SchemaTest.test_every_message_the_daemon_sent_is_valid
    test_schema.SchemaTest.test_the_session_made_every_kind_of_message
    test_schema.SchemaTest.test_every_request_the_client_sent_is_valid_and_the_bad_ones_are_not
    test_schema.SchemaTest.test_the_schema_refuses_what_the_daemon_must_not_send
    test_schema.RawSocketTest.test_raw_lines_are_valid_too
    test_mqtt_discovery.DiscoveryTest.test_every_payload_is_valid_for_its_component
    test_mqtt_discovery.DiscoveryTest.test_the_vacuum_takes_home_assistants_command_words_on_the_bridges_topic
    test_mqtt_discovery.DiscoveryTest.test_prefixes_and_names_from_the_config_are_used
    test_mqtt_discovery.DiscoveryTest.test_the_schema_refuses_what_home_assistant_would_not_take)
  string(REGEX REPLACE "^test_[a-z_]+\\." "" name ${test})
  add_test(NAME Python.${name}
           COMMAND ${BEHAVE_PYTHON3} -W error::ResourceWarning -m unittest -v ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Python.${name} PROPERTIES ENVIRONMENT "${python_env}")
endforeach()
