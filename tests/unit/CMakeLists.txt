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

behave_unit_test(unit_sim
  sim/world_loader_test.cpp
  sim/oi_conformance_test.cpp
  sim/safety_test.cpp
  sim/physics_test.cpp
  sim/sensors_test.cpp
  sim/determinism_faults_test.cpp)
target_link_libraries(unit_sim PRIVATE behave::sim)
target_compile_definitions(unit_sim PRIVATE BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
