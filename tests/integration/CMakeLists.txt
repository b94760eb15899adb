behave_integration_test(integration_sim sim_serve_test.cpp)
target_link_libraries(integration_sim PRIVATE behave::oi)

behave_integration_test(integration_daemon daemon_test.cpp)
target_compile_definitions(integration_daemon PRIVATE
  BEHAVE_DAEMON_BIN="$<TARGET_FILE:behaved>"
  BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
add_dependencies(integration_daemon behaved test_scripted test_wrong_abi)

behave_integration_test(integration_api api_test.cpp behavectl_test.cpp)
find_package(nlohmann_json 3.11 REQUIRED)
target_link_libraries(integration_api PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(integration_api PRIVATE
  BEHAVE_DAEMON_BIN="$<TARGET_FILE:behaved>"
  BEHAVE_CTL_BIN="$<TARGET_FILE:behavectl>"
  BEHAVE_TEST_PLUGIN_DIR="${BEHAVE_TEST_PLUGIN_DIR}")
add_dependencies(integration_api behaved behavectl test_scripted)
