# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
behave_unit_test(unit_sdk
  sdk/drive_command_test.cpp
  sdk/ir_character_test.cpp
  sdk/geometry_test.cpp
  sdk/param_binder_test.cpp
  sdk/testing_test.cpp
  sdk/frame_interval_test.cpp)
target_link_libraries(unit_sdk PRIVATE behave::sdk)

behave_unit_test(unit_oi
  oi/packets_test.cpp
  oi/packet_fields_test.cpp
  oi/frame_check_test.cpp
  oi/query_reply_test.cpp
  oi/stream_copies_test.cpp
  oi/commands_test.cpp
  oi/command_reader_test.cpp
  oi/stream_parser_test.cpp
  oi/decode_test.cpp
  oi/recording_test.cpp)
target_link_libraries(unit_oi PRIVATE behave::oi)

behave_unit_test(unit_sim
  sim/world_loader_test.cpp
  sim/oi_conformance_test.cpp
  sim/safety_test.cpp
  sim/physics_test.cpp
  sim/sensors_test.cpp
  sim/geometry_test.cpp
  sim/determinism_faults_test.cpp
  sim/svg_test.cpp)
target_link_libraries(unit_sim PRIVATE behave::sim)
target_compile_definitions(unit_sim PRIVATE BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

behave_unit_test(unit_core
  core/config_test.cpp
  core/plugin_host_test.cpp
  core/quarantine_store_test.cpp
  core/arbiter_test.cpp
  core/mode_manager_test.cpp
  core/controller_test.cpp
  core/safety_filter_test.cpp
  core/dock_pose_test.cpp
  core/api_request_test.cpp
  core/histogram_test.cpp
  core/install_layout_test.cpp)
target_link_libraries(unit_core PRIVATE behave::core)
target_compile_definitions(unit_core PRIVATE
  BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
add_dependencies(unit_core test_scripted test_wrong_abi test_no_entry test_hostile test_null_create
                 test_throwing_create test_throwing_static)

# Counts heap allocations per control tick; its own binary, as it replaces operator new
# (with malloc/free, which GCC cannot see are paired).
behave_unit_test(unit_core_alloc core/allocation_test.cpp)
target_link_libraries(unit_core_alloc PRIVATE behave::core)
target_compile_definitions(unit_core_alloc PRIVATE BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}"
                                                   BEHAVE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
add_dependencies(unit_core_alloc test_scripted docking obstacle_avoidance wall_following)
target_compile_options(unit_core_alloc PRIVATE -Wno-mismatched-new-delete)

behave_unit_test(unit_sim_runner sim/runner_test.cpp)
target_link_libraries(unit_sim_runner PRIVATE behave_sim_runner)
target_compile_definitions(unit_sim_runner PRIVATE BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
add_dependencies(unit_sim_runner test_scripted)

behave_unit_test(unit_plugins plugins/docking_test.cpp plugins/docking_lineup_test.cpp
                 plugins/obstacle_avoidance_test.cpp
                 plugins/wall_following_test.cpp plugins/exploration_test.cpp
                 plugins/sweep_record_test.cpp plugins/reversal_guard_test.cpp
                 ${PROJECT_SOURCE_DIR}/plugins/docking/sweep_record.cpp)
target_link_libraries(unit_plugins PRIVATE behave::core)
target_include_directories(unit_plugins PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_compile_definitions(unit_plugins PRIVATE BEHAVE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins"
                                                BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
add_dependencies(unit_plugins docking obstacle_avoidance wall_following)

# Loose regression guards on the shipped behaviours, config and worlds (the goals are in
# bench/behaviours.sh).
behave_unit_test(unit_behaviour_guards sim/behaviour_guards_test.cpp)
target_link_libraries(unit_behaviour_guards PRIVATE behave_sim_runner)
target_compile_definitions(unit_behaviour_guards PRIVATE
  BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BEHAVE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
add_dependencies(unit_behaviour_guards docking obstacle_avoidance wall_following)

# The I/O side's thread handoff types.
behave_unit_test(unit_io io/mailbox_test.cpp io/control_loop_test.cpp io/log_test.cpp
                 io/log_limiter_test.cpp io/device_watch_test.cpp io/latency_timer_test.cpp
                 io/status_line_test.cpp io/robot_wire_test.cpp io/fatal_stop_test.cpp)
target_link_libraries(unit_io PRIVATE behave_io behave_test_support)

behave_unit_test(unit_mqtt mqtt/bridge_config_test.cpp mqtt/messages_test.cpp)
target_link_libraries(unit_mqtt PRIVATE behave::mqtt_messages)
