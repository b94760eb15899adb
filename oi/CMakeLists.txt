# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The Create 2 OI codec: pure functions and byte-fed state machines, no I/O, no clock.
add_library(behave_oi STATIC
  src/commands.cpp
  src/command_reader.cpp
  src/decode.cpp
  src/frame_check.cpp
  src/query_reply.cpp
  src/recording.cpp
  src/sensor_encode.cpp
  src/stream_copies.cpp
  src/stream_parser.cpp)
add_library(behave::oi ALIAS behave_oi)
target_include_directories(behave_oi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(behave_oi PUBLIC behave::sdk)
behave_warnings(behave_oi)
