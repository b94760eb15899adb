// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A thread with an explicit stack size. std::thread takes the process default (8 MiB, from
// `ulimit -s`), which mlockall(MCL_FUTURE) must lock whole: under an ordinary user's
// RLIMIT_MEMLOCK (8 MiB on Debian) that alone fails the thread's creation.
#include <pthread.h>

#include <cstddef>
#include <functional>
#include <string>

#include "behave/result.hpp"

namespace behave::io {

class Thread {
 public:
  Thread() = default;
  ~Thread();  // joins
  Thread(const Thread&) = delete;
  Thread& operator=(const Thread&) = delete;

  // Starts `body` on a new thread named `name` (at most 15 characters) with `stack_bytes`
  // of stack; the error says why it could not.
  Status start(std::function<void()> body, std::size_t stack_bytes, const char* name);
  bool joinable() const { return started_; }
  void join();
  void detach();
  pthread_t native_handle() const { return handle_; }

 private:
  static void* trampoline(void* self);

  std::function<void()> body_;
  pthread_t handle_{};
  bool started_ = false;
};

}  // namespace behave::io
