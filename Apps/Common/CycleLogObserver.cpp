#include "Apps/Common/CycleLogObserver.h"

namespace cuefusion::app {

void CycleLogObserver::inputsReady(int robot_id, Cognition& cognition) {
  writer_.writeCycleInputs(robot_id, cognition);
}

void CycleLogObserver::cycleRan(int robot_id, Cognition& cognition) {
  writer_.writeOutputs(robot_id, cognition.blackboard());
  ++cycles_;
}

}  // namespace cuefusion::app
