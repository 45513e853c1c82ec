// A simulated robot whose cognition runs in another process (`cuefusion robot`), over LCM.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include "Framework/Blackboard.h"
#include "Messages/LcmRobotLink.h"
#include "Sim2D/Robot/RemoteCognition.h"

namespace cuefusion::app {

/// How long the simulator waits for a remote robot.
struct RemoteTimeouts {
  double startup_s = 60.0;      ///< for the first answer: the robot process may still be loading
  double resend_s = 0.5;        ///< until then, the first inputs are sent again this often
  double cycle_s = 5.0;         ///< for every later answer
  int max_missed_in_a_row = 3;  ///< then the robot is taken as gone (Error)
};

/// Sim2D's end of one remote robot: each cycle its inputs (raw image) and Sim2D's truth go out,
/// and the answer's WalkRequest and HeadRequest come back. A cycle without an answer in time
/// stands the robot still (counted); no first answer within startup_s, or max_missed_in_a_row
/// cycles without one, is an Error that says what to check.
class LcmRemoteCognition : public sim2d::RemoteCognition {
 public:
  LcmRemoteCognition(lcm::LCM& lcm, int robot_id, RemoteTimeouts timeouts = {})
      : client_(lcm, robot_id), robot_id_(robot_id), timeouts_(timeouts) {}
  Blackboard& blackboard() override { return blackboard_; }
  void runCycle() override;
  /// Cycles that got no answer in time (the robot stood still in them).
  [[nodiscard]] long missedCycles() const { return missed_cycles_; }

 private:
  Blackboard blackboard_;
  LcmRobotClient client_;
  int robot_id_;
  RemoteTimeouts timeouts_;
  bool answered_once_ = false;
  long missed_cycles_ = 0;
  int missed_in_a_row_ = 0;
};

}  // namespace cuefusion::app
