#include "Apps/Common/LcmRemoteCognition.h"

#include <cmath>
#include <string>

#include "Framework/Error.h"

#include "Messages/Converters.h"
#include "Representations/Motion/WalkRequest.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion::app {

void LcmRemoteCognition::runCycle() {
  const auto inputs = makeFrameInputs(robot_id_, blackboard_);
  std::optional<cuefusion_msgs::SimTruth> truth;
  if (blackboard_.get<GroundTruth>().valid) truth = makeSimTruth(robot_id_, blackboard_);
  const cuefusion_msgs::SimTruth* sent_truth = truth ? &*truth : nullptr;
  const auto milliseconds = [](double s) { return static_cast<int>(std::lround(s * 1000.0)); };
  std::optional<cuefusion_msgs::WalkCommand> answer;
  if (answered_once_) {
    answer = client_.exchange(inputs, milliseconds(timeouts_.cycle_s), sent_truth);
  } else {
    // Inputs published before the robot process subscribed are lost: send them again until it
    // answers (it answers a repeated cycle without running it twice).
    for (double waited_s = 0.0; !answer && waited_s < timeouts_.startup_s;
         waited_s += timeouts_.resend_s)
      answer = client_.exchange(inputs, milliseconds(timeouts_.resend_s), sent_truth);
  }
  if (answer) {
    applyWalkCommand(*answer, blackboard_);
    answered_once_ = true;
    missed_in_a_row_ = 0;
    return;
  }
  const std::string robot = "remote robot " + std::to_string(robot_id_);
  // Fragments of large (image) messages are dropped when the kernel's UDP receive buffer is
  // smaller than a message, and then nothing arrives at all.
  const std::string check =
      ": is `cuefusion robot --robot " + std::to_string(robot_id_) +
      "` running on the same --lcm URL and scenario? Images need net.core.rmem_max >= 2 MB "
      "(sysctl -w net.core.rmem_max=4194304) and recv_buf_size=4194304 in the robot's URL";
  if (!answered_once_)
    throw Error(robot + ": no answer to cycle " + std::to_string(inputs.cycle) + " within " +
                std::to_string(static_cast<int>(timeouts_.startup_s)) + " s" + check);
  blackboard_.get<WalkRequest>() = WalkRequest{};  // stand; the head keeps its last request
  ++missed_cycles_;
  if (++missed_in_a_row_ >= timeouts_.max_missed_in_a_row)
    throw Error(robot + ": no answer to " + std::to_string(missed_in_a_row_) +
                " cycles in a row (last " + std::to_string(inputs.cycle) + ")" + check);
}

}  // namespace cuefusion::app
