# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
find_package(benchmark REQUIRED)

# The bare C reference reader beside the daemon (bench/sense_to_act.sh).
enable_language(C)
add_executable(bench_bare_reader bare_reader.c)
target_compile_options(bench_bare_reader PRIVATE -Wall -Wextra -Wpedantic -Werror)

add_executable(bench_stream_parser stream_parser_bench.cpp)
target_link_libraries(bench_stream_parser PRIVATE behave::oi benchmark::benchmark)
behave_warnings(bench_stream_parser)

add_executable(bench_sim_lockstep sim_lockstep_bench.cpp)
target_link_libraries(bench_sim_lockstep PRIVATE behave::sim benchmark::benchmark)
target_compile_definitions(bench_sim_lockstep PRIVATE BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
behave_warnings(bench_sim_lockstep)

if(BEHAVE_BUILD_TESTS)  # these load the scripted test plugin
  add_executable(bench_control_step control_step_bench.cpp)
  target_link_libraries(bench_control_step PRIVATE behave::core benchmark::benchmark)
  target_compile_definitions(bench_control_step PRIVATE BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}"
                                                        BEHAVE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
  add_dependencies(bench_control_step test_scripted docking obstacle_avoidance wall_following)
  behave_warnings(bench_control_step)

  add_executable(bench_loop_jitter loop_jitter.cpp)
  target_link_libraries(bench_loop_jitter PRIVATE behave_io)
  target_compile_definitions(bench_loop_jitter PRIVATE BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
  add_dependencies(bench_loop_jitter test_scripted)
  behave_warnings(bench_loop_jitter)

  # The real daemon and simulator with the hostile test plugins (the integration tests' rig).
  add_executable(bench_supervisor supervisor_faults.cpp)
  target_link_libraries(bench_supervisor PRIVATE behave_test_support)
  target_compile_definitions(bench_supervisor PRIVATE
    BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BEHAVE_SIM_BIN="$<TARGET_FILE:behave-sim>"
    BEHAVE_DAEMON_BIN="$<TARGET_FILE:behaved>" BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
  add_dependencies(bench_supervisor behaved behave-sim test_hostile test_scripted)
  behave_warnings(bench_supervisor)
endif()

find_package(nlohmann_json 3.11 REQUIRED)
add_executable(bench_api api_bench.cpp)
target_link_libraries(bench_api PRIVATE nlohmann_json::nlohmann_json behave::tick)
behave_warnings(bench_api)

add_executable(bench_link_faults link_faults.cpp)
target_link_libraries(bench_link_faults PRIVATE behave::oi)
behave_warnings(bench_link_faults)
