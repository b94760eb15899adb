// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// A plugin that claims another SDK ABI version: the host must refuse it.
#include "behave/plugin.hpp"

namespace {
class Nothing : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params&) override { return {}; }
  std::optional<behave::Proposal> step(const behave::Context&) override { return std::nullopt; }
};
}  // namespace

extern "C" __attribute__((visibility("default"))) const behave::PluginDescriptor*
behave_plugin_descriptor() {
  static const behave::PluginDescriptor descriptor{
      behave::sdk_abi_version + 1, "wrong_abi", "built for a future SDK",
      []() -> behave::Behaviour* { return new Nothing(); }, [](behave::Behaviour* b) { delete b; }};
  return &descriptor;
}
