# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# BEHAVE_SANITIZE builds the whole tree, tests included, with ASan and UBSan; any
# UB report aborts the test that caused it.
if(BEHAVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# BEHAVE_SANITIZE_THREAD builds it with ThreadSanitizer, for the tests whose code crosses
# threads (the mailboxes, the control loop, the daemon and its API). Run them with
# TSAN_OPTIONS=halt_on_error=1 so a race ends the process that has it.
if(BEHAVE_SANITIZE_THREAD)
  if(BEHAVE_SANITIZE)
    message(FATAL_ERROR "BEHAVE_SANITIZE and BEHAVE_SANITIZE_THREAD cannot be combined")
  endif()
  # Asio's fenced blocks draw -Wtsan; its handlers are ordered by its own mutexes too.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -Wno-tsan)
  add_link_options(-fsanitize=thread)
endif()
# BEHAVE_BUILD_FUZZERS instruments the whole tree for the fuzzers: coverage guidance
# (fuzzer-no-link) and ASan/UBSan reach the parsers and validators the harnesses call, not
# only the harness files. Only the fuzz_* targets link libFuzzer's main.
if(BEHAVE_BUILD_FUZZERS)
  if(BEHAVE_SANITIZE OR BEHAVE_SANITIZE_THREAD)
    message(FATAL_ERROR "BEHAVE_BUILD_FUZZERS brings its own sanitizers")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
