# behave_man_page(<target> <section> <description>): a man page generated from the built
# program's --help by help2man, installed in man<section>. Skipped when help2man is absent.
find_program(HELP2MAN help2man)
function(behave_man_page target section description)
  if(NOT HELP2MAN)
    return()
  endif()
  set(page ${CMAKE_CURRENT_BINARY_DIR}/${target}.${section})
  add_custom_command(OUTPUT ${page}
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section ${section}
            --name ${description} --output ${page} $<TARGET_FILE:${target}>
    DEPENDS ${target}
    COMMENT "Generating the ${target} man page")
  add_custom_target(${target}_man ALL DEPENDS ${page})
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${section})
endfunction()
