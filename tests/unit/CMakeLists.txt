behave_unit_test(unit_sdk
  sdk/drive_command_test.cpp
  sdk/ir_character_test.cpp
  sdk/geometry_test.cpp)
target_link_libraries(unit_sdk PRIVATE behave::sdk)

behave_unit_test(unit_oi
  oi/packets_test.cpp
  oi/commands_test.cpp
  oi/command_reader_test.cpp
  oi/stream_parser_test.cpp
  oi/decode_test.cpp)
target_link_libraries(unit_oi PRIVATE behave::oi)
