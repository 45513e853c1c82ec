#pragma once
// A robot's cognition that runs elsewhere (another process, over LCM): Sim2D drives it through
// its boundary blackboard only, so Sim2D does not depend on the transport.

#include "Framework/Blackboard.h"

namespace cuefusion::sim2d {

/// The simulator's end of a remote cognition: each cycle the simulator writes the inputs
/// (FrameInfo, CameraImage, CameraInfo, JointAngles, SonarData, OdometryData, GroundTruth) on
/// blackboard() and calls runCycle(), which leaves the cycle's WalkRequest and HeadRequest there.
class RemoteCognition {
 public:
  virtual ~RemoteCognition() = default;
  virtual Blackboard& blackboard() = 0;
  virtual void runCycle() = 0;
};

}  // namespace cuefusion::sim2d
