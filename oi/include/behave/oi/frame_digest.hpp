// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A 64-bit FNV-1a digest of a stream frame's bytes: behave-sim and behaved can both write
// one per frame (--trace-frames), so that a run can be checked for frames the daemon took
// that the robot never sent.
#include <cstdint>
#include <span>

namespace behave::oi {

constexpr std::uint64_t frame_digest(std::span<const std::uint8_t> bytes) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (auto b : bytes) {
    hash ^= b;
    hash *= 1099511628211ULL;
  }
  return hash;
}

}  // namespace behave::oi
