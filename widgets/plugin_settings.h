#pragma once
// Parameter values remembered per plugin (QSettings group plugins/<id>), and the preset the default start
// uses for a plugin the user has not tuned yet (presets/<id>_conveyor.yaml, shipped with the plugin).
#include <optional>

#include "lidarbench/plugin/algorithm.h"

namespace lb {

// The saved values of `info` on top of its defaults (a saved value the schema refuses is skipped).
ParameterValues savedPluginParameters(const PluginInfo& info);
void savePluginParameters(const PluginInfo& info, const ParameterValues& values);
bool hasSavedPluginParameters(const PluginInfo& info);
// The shipped conveyor preset of `info` completed with its defaults; nullopt when there is none.
// Throws lb::Error when the preset does not fit the schema.
std::optional<ParameterValues> conveyorPreset(const PluginInfo& info);

}  // namespace lb
