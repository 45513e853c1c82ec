// Reruns one robot's cognition on the inputs of a cycle log and compares its motion outputs with
// the logged ones (`cuefusion replay`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "Framework/ConfigPaths.h"

namespace cuefusion::app {

/// What a replay found.
struct ReplayResult {
  long cycles = 0;      ///< the robot's logged inputs, each run as one cycle
  long compared = 0;    ///< logged outputs compared with the replayed ones
  long mismatches = 0;  ///< of those, outputs that differ in any field
  std::optional<long> first_mismatch_cycle;
  long activations_compared = 0;   ///< logged activation records (behaviour's options, states)
  long activation_mismatches = 0;  ///< of those, records the replayed behaviour did not repeat
  long bad_inputs = 0;  ///< inputs not intact (an image that did not decode, a bad game state)
  long events = 0;      ///< complete LCM events in the log, on any channel
  long undecodable_events = 0;  ///< events on our channels that did not decode (skipped)
  long trailing_bytes = 0;      ///< bytes after the last complete event (a log cut off)
  /// Modules whose logged parameters differ from the replaying configuration's.
  std::vector<std::string> modules_with_other_parameters;
  /// Every logged output compared and none differs, nor any activation record.
  [[nodiscard]] bool identical() const {
    return compared > 0 && mismatches == 0 && activation_mismatches == 0;
  }
};

/// Replays robot `robot_id`'s cycles of the log at `path` through a cognition built from `paths`
/// (each cycle with the Sim2D truth logged for it, or none). Throws Error when the log cannot be
/// opened.
ReplayResult replayCycleLog(const std::string& path, const ConfigPaths& paths, int robot_id);

}  // namespace cuefusion::app
