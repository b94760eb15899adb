# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# libFuzzer targets; configure with clang and -DBEHAVE_BUILD_FUZZERS=ON (scripts/fuzz does).
# cmake/Sanitizers.cmake instruments every library they call; here only libFuzzer's main is
# added.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BEHAVE_BUILD_FUZZERS needs clang (CXX=clang++)")
endif()

function(behave_fuzzer name source)
  add_executable(${name} ${source})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
  behave_warnings(${name})
endfunction()

behave_fuzzer(fuzz_stream_parser stream_parser_fuzz.cpp behave::oi)
behave_fuzzer(fuzz_command_reader command_reader_fuzz.cpp behave::oi)
behave_fuzzer(fuzz_api_request api_request_fuzz.cpp behave::config)
behave_fuzzer(fuzz_sensor_stream sensor_stream_fuzz.cpp behave::oi)
behave_fuzzer(fuzz_config config_fuzz.cpp behave::config)
behave_fuzzer(fuzz_world world_fuzz.cpp behave::sim)
