#include "Behavior/Engine/Option.h"

#include <stdexcept>

namespace cuefusion {

namespace {
constexpr int kMaxTransitionsPerCycle = 8;  // a cycle of transitions must not hang the robot
}

Option::Option(std::string name, std::vector<std::string> state_names)
    : name_(std::move(name)), state_names_(std::move(state_names)) {
  if (state_names_.empty()) throw std::invalid_argument("option '" + name_ + "' has no states");
}

void Option::run(OptionCycle& cycle) {
  now_s_ = cycle.time_s;
  if (last_cycle_ != cycle.cycle - 1 && last_cycle_ != cycle.cycle) {
    state_ = 0;
    option_start_s_ = state_start_s_ = cycle.time_s;
    onActivate();
  }
  last_cycle_ = cycle.cycle;
  for (int i = 0; i < kMaxTransitionsPerCycle; ++i) {
    const auto next = transition();
    if (!next) break;
    state_ = (*next >= 0 && *next < static_cast<int>(state_names_.size())) ? *next : 0;
    state_start_s_ = cycle.time_s;
  }
  if (cycle.graph != nullptr)
    cycle.graph->options.push_back({name_, stateName(), cycle.depth, optionTime(), stateTime()});
  action(cycle);
}

void Option::call(Option& sub, OptionCycle& cycle) {
  ++cycle.depth;
  sub.run(cycle);
  --cycle.depth;
}

}  // namespace cuefusion
