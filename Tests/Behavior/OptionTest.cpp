// The option layer: transitions before actions, time in state from the cycle clock,
// reactivation after a pause, sub-option calls and the activation record.
#include <gtest/gtest.h>

#include "Behavior/Engine/Option.h"

namespace cuefusion {
namespace {

enum class LampState { off, on, broken };

/// Switches on after 1 s off, off after 0.5 s on; counts its actions.
class Lamp : public StateOption<LampState> {
 public:
  Lamp() : StateOption("Lamp", {"off", "on", "broken"}) {}
  int actions = 0;
  int activations = 0;
  bool break_it = false;

 private:
  void onActivate() override { ++activations; }
  std::optional<LampState> next() override {
    if (break_it) return LampState::broken;
    if (state() == LampState::off && stateTime() >= 1.0) return LampState::on;
    if (state() == LampState::on && stateTime() >= 0.5) return LampState::off;
    return std::nullopt;
  }
  void action(OptionCycle&) override { ++actions; }
};

enum class RoomState { lit };

/// Calls the lamp as a sub-option.
class Room : public StateOption<RoomState> {
 public:
  explicit Room(Lamp& lamp) : StateOption("Room", {"lit"}), lamp_(lamp) {}
  bool call_lamp = true;

 private:
  std::optional<RoomState> next() override { return std::nullopt; }
  void action(OptionCycle& cycle) override {
    if (call_lamp) call(lamp_, cycle);
  }
  Lamp& lamp_;
};

struct Clock {
  std::int64_t cycle = 0;
  double dt = 0.1;
  ActivationGraph graph;
  void run(Option& option) {
    graph = {};
    OptionCycle c{cycle, static_cast<double>(cycle) * dt, &graph, 0};
    option.run(c);
    ++cycle;
  }
};

TEST(Option, TransitionsFollowTimeInState) {
  Lamp lamp;
  Clock clock;
  for (int i = 0; i < 10; ++i) {
    clock.run(lamp);
    EXPECT_EQ(lamp.stateName(), "off") << i;
  }
  clock.run(lamp);  // t = 1.0 s
  EXPECT_EQ(lamp.stateName(), "on");
  EXPECT_DOUBLE_EQ(lamp.stateTime(), 0.0);
  EXPECT_DOUBLE_EQ(lamp.optionTime(), 1.0);
  for (int i = 0; i < 4; ++i) clock.run(lamp);
  EXPECT_EQ(lamp.stateName(), "on");
  EXPECT_NEAR(lamp.stateTime(), 0.4, 1e-12);
  clock.run(lamp);
  EXPECT_EQ(lamp.stateName(), "off");
  EXPECT_EQ(lamp.actions, 16);  // one action per cycle, after the transitions
  EXPECT_EQ(lamp.activations, 1);
}

TEST(Option, StartsOverAfterACycleWithoutCall) {
  Lamp lamp;
  Room room(lamp);
  Clock clock;
  for (int i = 0; i < 12; ++i) clock.run(room);
  EXPECT_EQ(lamp.stateName(), "on");
  room.call_lamp = false;
  clock.run(room);
  room.call_lamp = true;
  clock.run(room);
  EXPECT_EQ(lamp.stateName(), "off");
  EXPECT_DOUBLE_EQ(lamp.optionTime(), 0.0);
  EXPECT_EQ(lamp.activations, 2);
}

TEST(Option, ActivationGraphRecordsCallersBeforeCalleesWithDepth) {
  Lamp lamp;
  Room room(lamp);
  Clock clock;
  for (int i = 0; i < 11; ++i) clock.run(room);
  ASSERT_EQ(clock.graph.options.size(), 2u);
  EXPECT_EQ(clock.graph.options[0].option, "Room");
  EXPECT_EQ(clock.graph.options[0].depth, 0);
  EXPECT_EQ(clock.graph.options[1].option, "Lamp");
  EXPECT_EQ(clock.graph.options[1].state, "on");
  EXPECT_EQ(clock.graph.options[1].depth, 1);
  EXPECT_DOUBLE_EQ(clock.graph.options[1].option_time_s, 1.0);
  room.call_lamp = false;
  clock.run(room);
  EXPECT_EQ(clock.graph.options.size(), 1u);
}

TEST(Option, EndlessTransitionsAreBoundedAndRecorded) {
  Lamp lamp;
  lamp.break_it = true;  // returns "broken" every time it is asked
  Clock clock;
  clock.run(lamp);
  EXPECT_EQ(lamp.stateName(), "broken");
  EXPECT_EQ(lamp.actions, 1);
  EXPECT_EQ(clock.graph.options.at(0).state, "broken");
}

}  // namespace
}  // namespace cuefusion
