// The simulated motion as a glTF 2.0 animation: one node (and one triangle mesh) per face,
// translation + rotation keyframes from SimulationResult::keyframe_pose, one embedded base64
// buffer. Metres, as glTF requires (the net is in mm).
#pragma once

#include <string>

#include "foldkit/net/net.hpp"
#include "foldkit/simulate/simulate_net.hpp"

namespace foldkit {

// The glTF JSON text.
std::string simulation_to_gltf(const Net& net, const SimulationResult& result);
// Writes it atomically; throws OutputError.
void write_simulation_gltf(const std::string& path, const Net& net, const SimulationResult& result);

}  // namespace foldkit
