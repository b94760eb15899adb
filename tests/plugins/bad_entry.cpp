// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Plugins whose entry points misbehave, one .so each (BAD_ENTRY picks which):
//   1: create() returns null; 2: create() throws; 3: a static initialiser throws at dlopen.
#include <stdexcept>

#include "behave/plugin.hpp"

namespace {

class Nothing : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params&) override { return {}; }
  std::optional<behave::Proposal> step(const behave::Context&) override { return std::nullopt; }
};

behave::Behaviour* create() {
#if BAD_ENTRY == 1
  return nullptr;
#elif BAD_ENTRY == 2
  throw std::runtime_error("create exploded");
#else
  return new Nothing;
#endif
}
void destroy(behave::Behaviour* b) {
  delete b;
}

#if BAD_ENTRY == 3
struct Explodes {
  Explodes() { throw std::runtime_error("static initialiser exploded"); }
};
const Explodes at_load;
#endif

const behave::PluginDescriptor descriptor{behave::sdk_abi_version, "bad_entry", "tests only",
                                          create, destroy};

}  // namespace

extern "C" __attribute__((visibility("default"))) const behave::PluginDescriptor*
behave_plugin_descriptor() {
  return &descriptor;
}
