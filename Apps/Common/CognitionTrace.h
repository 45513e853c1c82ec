// One line of a robot's cognition every few cycles (pose, walk request, tracks, percepts and the
// nearby truth), for finding why a navigation run failed; used by `experiment navigation
// --trace` and `demo --trace`.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace cuefusion::sim2d {
class Simulator;
}

namespace cuefusion::app {

/// Call after every cycle: every third one (0.1 s) prints robot `robot_id`'s line to `out`
/// ("trace LABEL SEED t ..."), robot-frame points; nothing for a robot without cognition. Truth
/// is listed for obstacles within 2.5 m.
void printCognitionTrace(std::FILE* out, const std::string& label, std::uint64_t seed,
                         sim2d::Simulator& sim, int robot_id);

}  // namespace cuefusion::app
