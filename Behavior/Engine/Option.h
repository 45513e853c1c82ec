#pragma once
// A small option/state-machine layer in plain C++ (in the spirit of CABSL): an option is a
// state machine whose transitions run before its state's action; an option keeps its state
// while it is called every cycle and starts over in its initial state when it was not called
// in the previous cycle; options call sub-options from their actions; every run is recorded
// in the ActivationGraph.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "Representations/Behavior/ActivationGraph.h"

namespace cuefusion {

/// One cycle of the option layer: the clock (from FrameInfo) and the activation record.
struct OptionCycle {
  std::int64_t cycle = 0;
  double time_s = 0.0;
  ActivationGraph* graph = nullptr;  ///< may be null (nothing recorded)
  int depth = 0;
};

/// A state machine option; states are indices into the names given at construction.
class Option {
 public:
  Option(std::string name, std::vector<std::string> state_names);
  Option(const Option&) = delete;
  Option& operator=(const Option&) = delete;
  virtual ~Option() = default;

  /// Runs the option for this cycle: (re)activation, transitions, record, action.
  void run(OptionCycle& cycle);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int stateIndex() const { return state_; }
  [[nodiscard]] const std::string& stateName() const { return state_names_[state_]; }
  /// Time since the current state was entered (0 in the cycle it was entered).
  [[nodiscard]] double stateTime() const { return now_s_ - state_start_s_; }
  /// Time since the option became active.
  [[nodiscard]] double optionTime() const { return now_s_ - option_start_s_; }

 protected:
  /// Called when the option becomes active (first call, or after a cycle without a call).
  virtual void onActivate() {}
  /// The next state, or nothing to stay; returning the current state re-enters it (its
  /// time restarts). Evaluated repeatedly (bounded) until no transition fires.
  virtual std::optional<int> transition() = 0;
  /// The current state's action; may call sub-options with call().
  virtual void action(OptionCycle& cycle) = 0;
  /// Runs a sub-option one level deeper.
  static void call(Option& sub, OptionCycle& cycle);

 private:
  std::string name_;
  std::vector<std::string> state_names_;
  int state_ = 0;
  std::int64_t last_cycle_ = -2;
  double now_s_ = 0.0;
  double option_start_s_ = 0.0;
  double state_start_s_ = 0.0;
};

/// An Option whose states are the enum E (values 0..n-1 matching the names).
template <class E>
class StateOption : public Option {
 public:
  using Option::Option;

 protected:
  [[nodiscard]] E state() const { return static_cast<E>(stateIndex()); }
  virtual std::optional<E> next() = 0;

 private:
  std::optional<int> transition() final {
    const auto n = next();
    if (!n) return std::nullopt;
    return static_cast<int>(*n);
  }
};

}  // namespace cuefusion
