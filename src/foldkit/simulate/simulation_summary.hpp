// The JSON summary of a simulation (docs/simulate.md): whether the net reached its folded
// state, the angle error, the first contact, and the settings that produced it.
#pragma once

#include <string>

#include "foldkit/net/net.hpp"
#include "foldkit/simulate/simulate_net.hpp"

namespace foldkit {

// `net_path` is recorded as given. Wall time is the only non-deterministic field ("seconds").
std::string simulation_summary_json(const std::string& net_path, const Net& net, const SimulateOptions& options,
                                    const SimulationResult& result);

}  // namespace foldkit
