// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Replaces every form of operator new and delete: libstdc++ routes the array, nothrow and
// sized forms through the plain ones, but a sanitizer runtime replaces each form itself, so
// each is counted here. Counting is one thread-local add per call.
#include "behave/alloc/held_bytes.hpp"

#include <malloc.h>

#include <cstdlib>
#include <new>

namespace {

thread_local std::int64_t held = 0;

std::int64_t usable(void* p) {
  return static_cast<std::int64_t>(::malloc_usable_size(p));
}

}  // namespace

namespace behave::alloc {

std::int64_t thread_held_bytes() {
  return held;
}

}  // namespace behave::alloc

void* operator new(std::size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (!p) throw std::bad_alloc();
  held += usable(p);
  return p;
}

void operator delete(void* p) noexcept {
  if (!p) return;
  held -= usable(p);
  std::free(p);
}

void* operator new(std::size_t size, std::align_val_t align) {
  const auto alignment = static_cast<std::size_t>(align);
  const std::size_t rounded = (size + alignment - 1) / alignment * alignment;
  void* p = std::aligned_alloc(alignment, rounded == 0 ? alignment : rounded);
  if (!p) throw std::bad_alloc();
  held += usable(p);
  return p;
}

void operator delete(void* p, std::align_val_t) noexcept {
  if (!p) return;
  held -= usable(p);
  std::free(p);
}

void operator delete(void* p, std::size_t) noexcept {
  ::operator delete(p);
}

void operator delete(void* p, std::size_t, std::align_val_t align) noexcept {
  ::operator delete(p, align);
}

void* operator new[](std::size_t size) {
  return ::operator new(size);
}

void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (...) {
    return nullptr;
  }
}

void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return ::operator new(size, std::nothrow);
}

void* operator new[](std::size_t size, std::align_val_t align) {
  return ::operator new(size, align);
}

void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size, align);
  } catch (...) {
    return nullptr;
  }
}

void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  return ::operator new(size, align, std::nothrow);
}

void operator delete[](void* p) noexcept {
  ::operator delete(p);
}

void operator delete[](void* p, std::size_t) noexcept {
  ::operator delete(p);
}

void operator delete(void* p, const std::nothrow_t&) noexcept {
  ::operator delete(p);
}

void operator delete[](void* p, const std::nothrow_t&) noexcept {
  ::operator delete(p);
}

void operator delete[](void* p, std::align_val_t align) noexcept {
  ::operator delete(p, align);
}

void operator delete[](void* p, std::size_t, std::align_val_t align) noexcept {
  ::operator delete(p, align);
}

void operator delete(void* p, std::align_val_t align, const std::nothrow_t&) noexcept {
  ::operator delete(p, align);
}

void operator delete[](void* p, std::align_val_t align, const std::nothrow_t&) noexcept {
  ::operator delete(p, align);
}
