# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Where configuration goes, decided at install time so that cpack's /usr and a scratch
# prefix both come out right (GNUInstallDirs' rule; install_layout.cpp reads it back):
# /etc with the /usr prefix, <prefix>/etc with any other. BEHAVE_INSTALL_ETC_CODE sets
# `behave_etc` in an install(CODE) script.
set(BEHAVE_INSTALL_ETC_CODE [[
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(behave_etc "/etc")
  else()
    set(behave_etc "${CMAKE_INSTALL_PREFIX}/etc")
  endif()
]])

# behave_install_etc(<file> <subdir>): install <file> into that /etc/<subdir>.
function(behave_install_etc file subdir)
  get_filename_component(source ${file} ABSOLUTE)
  install(CODE "${BEHAVE_INSTALL_ETC_CODE}
    file(INSTALL DESTINATION \"\${behave_etc}/${subdir}\" TYPE FILE FILES \"${source}\")")
endfunction()
