# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Warnings are errors for every target the project builds.
function(behave_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Werror)
endfunction()
