# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Debian packages (cpack -G DEB in the build directory):
#   behave      the daemon, behavectl, behave-sim, the plugins, config, unit, udev rule
#   behave-dev  the plugin SDK: headers, the CMake package behave::sdk, pkg-config
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME behave)
set(CPACK_PACKAGE_VENDOR "behave")
include(${CMAKE_CURRENT_LIST_DIR}/PackageDocs.cmake)
set(CPACK_PACKAGE_CONTACT "${BEHAVE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# Absolute destinations (/etc) land in the package root, not on this machine.
# The package installs with the /usr prefix whatever this build was configured with.
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL daemon dev python)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)

set(CPACK_DEBIAN_DAEMON_PACKAGE_NAME behave)
# The first line of each description is its summary; the rest stays within 80 columns.
set(CPACK_DEBIAN_DAEMON_DESCRIPTION "behaviour-based control daemon for the iRobot Create 2
behaved owns the serial link to the robot's Open Interface and runs behaviour
plugins (docking, obstacle avoidance, wall following) at a fixed rate under
systemd; behavectl shows and changes its state; behave-sim is a simulated
Create 2 to try it without one.")
set(CPACK_DEBIAN_DAEMON_PACKAGE_SHLIBDEPS ON)
# adduser: the postinst falls back to it where systemd-sysusers is absent.
set(CPACK_DEBIAN_DAEMON_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_DAEMON_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/packaging/debian/postinst
    ${PROJECT_SOURCE_DIR}/packaging/debian/prerm
    ${PROJECT_SOURCE_DIR}/packaging/debian/postrm
    ${PROJECT_SOURCE_DIR}/packaging/debian/conffiles)
set(CPACK_DEBIAN_DAEMON_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)

set(CPACK_DEBIAN_DEV_PACKAGE_NAME behave-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_DEV_DESCRIPTION "plugin SDK for behaved, the iRobot Create 2 behaviour daemon
Header-only C++20 SDK for writing behaviour plugins: find_package(behave)
gives the behave::sdk target and behave_add_plugin(); pkg-config module
behave.")
set(CPACK_DEBIAN_DEV_PACKAGE_SUGGESTS "behave (= ${PROJECT_VERSION})")

set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-behave)
set(CPACK_DEBIAN_PYTHON_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "python3:any")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "Python client for behaved, the iRobot Create 2 behaviour daemon
Standard-library-only client for the daemon's socket API: status, watch,
mode, enable, disable, drive, reload and stats, with errors as exceptions.
Example in /usr/share/doc/python3-behave/examples.")
set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "behave (= ${PROJECT_VERSION})")

include(CPack)
