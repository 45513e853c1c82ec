// Writes a cycle log of a simulated run: every cognition's parameters once, then per cycle its
// inputs (with Sim2D's truth) and its motion output, as `cuefusion replay` reads them.
#pragma once

#include <string>

#include "Messages/CycleLog.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::app {

/// A CognitionObserver that logs what crosses each robot's sensor boundary.
class CycleLogObserver : public sim2d::CognitionObserver {
 public:
  /// Opens (truncates) the log; throws Error when it cannot.
  explicit CycleLogObserver(const std::string& path) : writer_(path) {}
  void inputsReady(int robot_id, Cognition& cognition) override;
  void cycleRan(int robot_id, Cognition& cognition) override;
  /// Cycles logged, over all robots.
  [[nodiscard]] long cycles() const { return cycles_; }

 private:
  CycleLogWriter writer_;
  long cycles_ = 0;
};

}  // namespace cuefusion::app
