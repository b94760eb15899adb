// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/loaded_plugin.hpp"

namespace behave::core {

LoadedPlugin::LoadedPlugin(std::shared_ptr<void> library, const PluginDescriptor* descriptor,
                           Behaviour* instance)
    : library_(std::move(library)),
      descriptor_(descriptor),
      instance_(instance, descriptor->destroy) {}

}  // namespace behave::core
