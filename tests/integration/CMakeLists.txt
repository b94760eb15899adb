behave_integration_test(integration_sim sim_serve_test.cpp)
target_link_libraries(integration_sim PRIVATE behave::oi)
