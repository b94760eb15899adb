// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What a behaviour plugin exports: one extern "C" function returning its descriptor.
//
//   class MyBehaviour : public behave::Behaviour { ... };
//   BEHAVE_PLUGIN(MyBehaviour, "my_behaviour", "what it does")
#include <cstdint>

#include "behave/behaviour.hpp"
#include "behave/param_binder.hpp"
#include "behave/version.hpp"

namespace behave {

struct PluginDescriptor {
  std::uint32_t abi_version;
  const char* name;
  const char* description;
  Behaviour* (*create)();
  void (*destroy)(Behaviour*);
};

inline constexpr const char* plugin_entry_symbol = "behave_plugin_descriptor";

}  // namespace behave

#define BEHAVE_PLUGIN(Class, plugin_name, plugin_description)                         \
  extern "C" __attribute__((visibility("default"))) const ::behave::PluginDescriptor* \
  behave_plugin_descriptor() {                                                        \
    static const ::behave::PluginDescriptor descriptor{                               \
        ::behave::sdk_abi_version, plugin_name, plugin_description,                   \
        []() -> ::behave::Behaviour* { return new Class(); },                         \
        [](::behave::Behaviour* b) { delete b; }};                                    \
    return &descriptor;                                                               \
  }
