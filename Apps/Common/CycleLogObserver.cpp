#include "Apps/Common/CycleLogObserver.h"

#include "Representations/Infrastructure/FrameInfo.h"

namespace cuefusion::app {

void CycleLogObserver::inputsReady(int robot_id, Cognition& cognition) {
  // A robot's parameters lead its events, so a replay can check its configuration first.
  if (robots_with_parameters_.insert(robot_id).second)
    writer_.writeParameters(robot_id, cognition, cognition.blackboard().get<FrameInfo>().time_s);
  writer_.writeInputs(robot_id, cognition.blackboard());
}

void CycleLogObserver::cycleRan(int robot_id, Cognition& cognition) {
  writer_.writeOutputs(robot_id, cognition.blackboard());
  ++cycles_;
}

}  // namespace cuefusion::app
