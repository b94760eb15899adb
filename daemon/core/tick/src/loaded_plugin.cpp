#include "behave/core/loaded_plugin.hpp"

namespace behave::core {

LoadedPlugin::LoadedPlugin(std::shared_ptr<void> library, const PluginDescriptor* descriptor)
    : library_(std::move(library)),
      descriptor_(descriptor),
      instance_(descriptor->create(), descriptor->destroy) {}

}  // namespace behave::core
