// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/thread.hpp"

#include <limits.h>

#include <algorithm>
#include <cstring>

namespace behave::io {

Thread::~Thread() {
  join();
}

Status Thread::start(std::function<void()> body, std::size_t stack_bytes, const char* name) {
  if (started_) return Error{std::string("thread ") + name + " is already running"};
  body_ = std::move(body);
  pthread_attr_t attr;
  ::pthread_attr_init(&attr);
  ::pthread_attr_setstacksize(&attr, std::max<std::size_t>(stack_bytes, PTHREAD_STACK_MIN));
  const int rc = ::pthread_create(&handle_, &attr, &Thread::trampoline, this);
  ::pthread_attr_destroy(&attr);
  if (rc != 0) return Error{std::string("cannot start thread ") + name + ": " + std::strerror(rc)};
  started_ = true;
  ::pthread_setname_np(handle_, name);
  return {};
}

void Thread::join() {
  if (!started_) return;
  ::pthread_join(handle_, nullptr);
  started_ = false;
}

void Thread::detach() {
  if (!started_) return;
  ::pthread_detach(handle_);
  started_ = false;
}

void* Thread::trampoline(void* self) {
  static_cast<Thread*>(self)->body_();
  return nullptr;
}

}  // namespace behave::io
