add_subdirectory(core)

find_package(Boost 1.74 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
include(GNUInstallDirs)


# The daemon's I/O side: serial link, control thread, signals, notify. Only main.cpp and the
# tests include it.
add_library(behave_io STATIC
  io/src/api_server.cpp
  io/src/control_loop.cpp
  io/src/daemon.cpp
  io/src/fatal_signals.cpp
  io/src/log.cpp
  io/src/notify.cpp
  io/src/serial_link.cpp
  io/src/status_json.cpp)
target_include_directories(behave_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io/include)
target_link_libraries(behave_io PUBLIC behave::core Boost::headers spdlog::spdlog Threads::Threads)
target_compile_definitions(behave_io PRIVATE BEHAVE_VERSION="${PROJECT_VERSION}")
behave_warnings(behave_io)

add_executable(behaved main.cpp)
target_link_libraries(behaved PRIVATE behave_io CLI11::CLI11)
target_compile_definitions(behaved PRIVATE BEHAVE_VERSION="${PROJECT_VERSION}")
behave_warnings(behaved)
install(TARGETS behaved RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man page is generated from --help (help2man runs the built binary).
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT behaved.8
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 8
            --name "behaviour-based control daemon for the iRobot Create 2"
            --output behaved.8 $<TARGET_FILE:behaved>
    DEPENDS behaved
    COMMENT "Generating the behaved man page")
  add_custom_target(behaved_man ALL DEPENDS behaved.8)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/behaved.8 DESTINATION ${CMAKE_INSTALL_MANDIR}/man8)
endif()
