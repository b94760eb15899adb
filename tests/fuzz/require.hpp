// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What a fuzz target checks of an accepted input: a broken invariant aborts, which libFuzzer
// reports as a crash with the input that caused it.
#include <cstdlib>

namespace behave::fuzz {

inline void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace behave::fuzz
