#include "Behavior/BehaviorControl/BehaviorControl.h"

#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void BehaviorControl::think() {
  if (ran_ && frame->cycle == last_cycle_) return;
  ran_ = true;
  last_cycle_ = frame->cycle;
  motion_ = MotionRequest{};
  head_ = HeadRequest{};
  graph_ = ActivationGraph{};
  status_ = BehaviorStatus{};
  world_ = {&*frame, &*pose, &*obstacles, &motion_, &head_, &status_};
  OptionCycle cycle{frame->cycle, frame->time_s, &graph_, 0};
  root_.run(cycle);
}

void BehaviorControl::update(MotionRequest& out) {
  think();
  out = motion_;
}

void BehaviorControl::update(HeadRequest& out) {
  think();
  out = head_;
}

void BehaviorControl::update(ActivationGraph& out) {
  think();
  out = graph_;
}

void BehaviorControl::update(BehaviorStatus& out) {
  think();
  out = status_;
}

CUEFUSION_MODULE(BehaviorControl, "Behavior")

}  // namespace cuefusion
