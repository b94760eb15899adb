# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
include(GNUInstallDirs)

add_executable(behavectl main.cpp client.cpp format.cpp record.cpp)
target_link_libraries(behavectl PRIVATE behave::sdk behave::oi CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
target_compile_definitions(behavectl PRIVATE BEHAVE_VERSION="${PROJECT_VERSION}")
behave_warnings(behavectl)

include(${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake)
behave_man_page(behavectl 1 "status and control of behaved, the iRobot Create 2 behaviour daemon"
                INCLUDE ${PROJECT_SOURCE_DIR}/docs/man/behavectl.h2m HELP_OPTION --help-all)

install(TARGETS behavectl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES behavectl.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME behavectl)
