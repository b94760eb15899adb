# behave_install_etc(<file> <subdir>): install <file> into /etc/<subdir> with the /usr prefix
# (the .deb) and into <prefix>/etc/<subdir> with any other, decided at install time so that
# cpack's /usr and a scratch prefix both come out right (see install_layout.cpp).
function(behave_install_etc file subdir)
  get_filename_component(source ${file} ABSOLUTE)
  install(CODE "
    if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
      set(behave_etc \"/etc\")
    else()
      set(behave_etc \"\${CMAKE_INSTALL_PREFIX}/etc\")
    endif()
    file(INSTALL DESTINATION \"\${behave_etc}/${subdir}\" TYPE FILE FILES \"${source}\")
  ")
endfunction()
