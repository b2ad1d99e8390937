#pragma once
// Reading a sensor trajectory (velocity, or an animated path of keyframes) from scene YAML.
#include <yaml-cpp/yaml.h>

#include "lidarbench/sim/scene.h"
#include "sim/scene_yaml.h"

namespace lb::sim::detail {

// `node` is the trajectory map: {velocity, yaw_rate, length} or {path | keyframes: [{t, x, y, z, roll,
// pitch, yaw}, …], interpolation: catmull_rom|linear, loop}. Fills `out` (its start pose is kept unless
// a path replaces it).
void readTrajectory(const SceneReader& reader, const YAML::Node& node, Trajectory& out);

}  // namespace lb::sim::detail
