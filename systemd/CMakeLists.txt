# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The unit, the udev rule and the sysusers/tmpfiles entries. systemd reads units, rules and
# these from /usr/lib (Debian 12 is merged-/usr), so they go under the prefix's lib/.

# The unit names the binaries by absolute path: written at install time for the prefix it is
# installed to, and once here for the build tree so systemd-analyze can check it.
include(${PROJECT_SOURCE_DIR}/cmake/InstallEtc.cmake)
# behave_install_unit(<unit> <config>): <unit>.in with the prefix's bin/ and /etc/behaved/<config>.
function(behave_install_unit unit config)
  set(template ${CMAKE_CURRENT_SOURCE_DIR}/${unit}.in)
  install(CODE "${BEHAVE_INSTALL_ETC_CODE}
    file(READ \"${template}\" unit)
    string(REPLACE \"@BINDIR@\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\" unit \"\${unit}\")
    string(REPLACE \"@CONFIG@\" \"\${behave_etc}/behaved/${config}\" unit \"\${unit}\")
    file(WRITE \"${CMAKE_CURRENT_BINARY_DIR}/installed/${unit}\" \"\${unit}\")
    file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\" TYPE FILE
         FILES \"${CMAKE_CURRENT_BINARY_DIR}/installed/${unit}\")
  ")
endfunction()
behave_install_unit(behaved.service behaved.toml)
behave_install_unit(behave-mqtt.service behave-mqtt.toml)

set(BINDIR ${CMAKE_BINARY_DIR}/daemon)
set(CONFIG ${PROJECT_SOURCE_DIR}/config/behaved.toml)
configure_file(behaved.service.in ${CMAKE_CURRENT_BINARY_DIR}/behaved.service @ONLY)
set(BINDIR ${CMAKE_BINARY_DIR}/mqtt)
set(CONFIG ${PROJECT_SOURCE_DIR}/config/behave-mqtt.toml)
configure_file(behave-mqtt.service.in ${CMAKE_CURRENT_BINARY_DIR}/behave-mqtt.service @ONLY)

install(FILES 60-create2.rules DESTINATION lib/udev/rules.d)
install(FILES behaved.sysusers DESTINATION lib/sysusers.d RENAME behaved.conf)
install(FILES behaved.tmpfiles DESTINATION lib/tmpfiles.d RENAME behaved.conf)
