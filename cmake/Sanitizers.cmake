# BEHAVE_SANITIZE builds the whole tree, tests included, with ASan and UBSan; any
# UB report aborts the test that caused it.
if(BEHAVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
