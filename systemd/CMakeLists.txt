# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The unit, the udev rule and the sysusers/tmpfiles entries. systemd reads units, rules and
# these from /usr/lib (Debian 12 is merged-/usr), so they go under the prefix's lib/.

# The unit names the binaries by absolute path: written at install time for the prefix it is
# installed to, and once here for the build tree so systemd-analyze can check it.
set(unit_template ${CMAKE_CURRENT_SOURCE_DIR}/behaved.service.in)
include(${PROJECT_SOURCE_DIR}/cmake/InstallEtc.cmake)
install(CODE "${BEHAVE_INSTALL_ETC_CODE}
  file(READ \"${unit_template}\" unit)
  string(REPLACE \"@BINDIR@\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\" unit \"\${unit}\")
  string(REPLACE \"@CONFIG@\" \"\${behave_etc}/behaved/behaved.toml\" unit \"\${unit}\")
  file(WRITE \"${CMAKE_CURRENT_BINARY_DIR}/installed/behaved.service\" \"\${unit}\")
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\" TYPE FILE
       FILES \"${CMAKE_CURRENT_BINARY_DIR}/installed/behaved.service\")
")

set(BINDIR ${CMAKE_BINARY_DIR}/daemon)
set(CONFIG ${PROJECT_SOURCE_DIR}/config/behaved.toml)
configure_file(behaved.service.in ${CMAKE_CURRENT_BINARY_DIR}/behaved.service @ONLY)

install(FILES 60-create2.rules DESTINATION lib/udev/rules.d)
install(FILES behaved.sysusers DESTINATION lib/sysusers.d RENAME behaved.conf)
install(FILES behaved.tmpfiles DESTINATION lib/tmpfiles.d RENAME behaved.conf)
