# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

# The simulated robot as a library: the lockstep API for tests and the runner.
add_library(behave_sim STATIC
  src/geometry.cpp
  src/oi_state.cpp
  src/pty.cpp
  src/recording_file.cpp
  src/replay.cpp
  src/robot_body.cpp
  src/sensors.cpp
  src/serve.cpp
  src/simulation.cpp
  src/svg.cpp
  src/world_loader.cpp)
add_library(behave::sim ALIAS behave_sim)
target_include_directories(behave_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(behave_sim PUBLIC behave::oi behave::toml Eigen3::Eigen)
behave_warnings(behave_sim)

# The lockstep runner: the real control core and plugins against the simulated robot.
find_package(nlohmann_json 3.11 REQUIRED)
add_library(behave_sim_runner STATIC src/runner.cpp src/run_command.cpp src/replay_decisions.cpp)
target_link_libraries(behave_sim_runner PUBLIC behave_sim behave::core behave::alloc
                                               nlohmann_json::nlohmann_json)
behave_warnings(behave_sim_runner)

add_executable(behave-sim src/main.cpp)
target_link_libraries(behave-sim PRIVATE behave_sim_runner CLI11::CLI11)
target_compile_definitions(behave-sim PRIVATE BEHAVE_VERSION="${PROJECT_VERSION}")
behave_warnings(behave-sim)
install(TARGETS behave-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
include(${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake)
behave_man_page(behave-sim 1 "a simulated iRobot Create 2 speaking the Open Interface on a pty"
                INCLUDE ${PROJECT_SOURCE_DIR}/docs/man/behave-sim.h2m HELP_OPTION --help-all)
