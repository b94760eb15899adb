// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Drives straight at BEHAVE_TEST_VERSION x 100 mm/s: two builds of this file stand for a
// plugin before and after a rebuild, for the reload tests. The counter is an inline static
// of a template, which GCC makes an STB_GNU_UNIQUE symbol: dlclose then leaves the library
// loaded for good, as it does for many real C++ plugins.
#include "behave/plugin.hpp"

namespace {

template <int Version>
struct Steps {
  static inline long count = 0;
};

class Versioned : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params&) override { return {}; }
  std::optional<behave::Proposal> step(const behave::Context&) override {
    ++Steps<BEHAVE_TEST_VERSION>::count;
    return behave::Proposal{behave::DriveCommand::straight(100.0 * BEHAVE_TEST_VERSION),
                            "versioned"};
  }
};

}  // namespace

BEHAVE_PLUGIN(Versioned, "versioned", "drives at its build's version x 100 mm/s (tests only)")
