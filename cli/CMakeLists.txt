find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
include(GNUInstallDirs)

add_executable(behavectl main.cpp client.cpp format.cpp)
target_link_libraries(behavectl PRIVATE behave::sdk CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(behavectl PRIVATE BEHAVE_VERSION="${PROJECT_VERSION}")
behave_warnings(behavectl)

# The man page is generated from --help (help2man runs the built binary).
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT behavectl.1
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr
            --name "status and control of behaved, the iRobot Create 2 behaviour daemon"
            --output behavectl.1 $<TARGET_FILE:behavectl>
    DEPENDS behavectl
    COMMENT "Generating the behavectl man page")
  add_custom_target(behavectl_man ALL DEPENDS behavectl.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/behavectl.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

install(TARGETS behavectl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES behavectl.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME behavectl)
