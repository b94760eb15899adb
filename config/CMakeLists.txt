# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
include(${PROJECT_SOURCE_DIR}/cmake/InstallEtc.cmake)
behave_install_etc(behaved.toml behaved)
install(DIRECTORY worlds/ DESTINATION ${BEHAVE_WORLD_INSTALL_DIR} FILES_MATCHING PATTERN "*.toml")
behave_install_etc(behave-mqtt.toml behaved)
