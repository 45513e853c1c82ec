// Uses<> sees last cycle, outputs are reset unless persistent, instances share nothing.
#include <gtest/gtest.h>

#include <algorithm>

#include "Framework/Cognition.h"
#include "Tests/Framework/ToyModules.h"
#include "Tests/Support/TempConfig.h"

namespace cuefusion {
namespace {

using test::TempConfig;

TEST(CycleSemantics, UsesSeesThePreviousCyclesValue) {
  TempConfig config;
  config.write("Default/modules.yaml",
               "boundary: [FrameInfo]\nproviders:\n  ToyCounter: CounterProducer\n"
               "  ToyEcho: EchoReader\n");
  Cognition cognition(config.paths());
  const auto order = cognition.order();
  // The reader runs after the producer, so a same-cycle read would see the new value.
  ASSERT_EQ(order, (std::vector<std::string>{"CounterProducer", "EchoReader"}));
  auto& frame = cognition.blackboard().get<FrameInfo>();
  for (int cycle = 0; cycle < 4; ++cycle) {
    frame.cycle = cycle;
    cognition.runCycle();
    EXPECT_EQ(cognition.blackboard().get<ToyCounter>().value, cycle);
    // Cycle 0 sees the value-initialised representation.
    EXPECT_EQ(cognition.blackboard().get<ToyEcho>().value, cycle == 0 ? -1 : cycle - 1);
  }
}

TEST(CycleSemantics, OutputsAreResetUnlessPersistent) {
  TempConfig config;
  config.write("Default/modules.yaml",
               "providers:\n  ToyTransient: Incrementer\n  ToyPersistent: Incrementer\n");
  Cognition cognition(config.paths());
  for (int i = 0; i < 5; ++i) cognition.runCycle();
  EXPECT_EQ(cognition.blackboard().get<ToyTransient>().increments, 1);
  EXPECT_EQ(cognition.blackboard().get<ToyPersistent>().increments, 5);
}

TEST(CycleSemantics, OnlySelectedOutputsOfAModuleRun) {
  TempConfig config;
  config.write("Default/modules.yaml", "providers:\n  ToyTransient: Incrementer\n");
  Cognition cognition(config.paths());
  cognition.runCycle();
  EXPECT_EQ(cognition.blackboard().get<ToyTransient>().increments, 1);
  EXPECT_EQ(cognition.blackboard().get<ToyPersistent>().increments, 0);
}

TEST(CycleSemantics, TwoCognitionInstancesShareNothing) {
  TempConfig config;
  config.write("Default/modules.yaml",
               "boundary: [FrameInfo]\nproviders:\n  ToyB: AlphaConsumer\n  ToyA: ZetaProducer\n"
               "  ToyPersistent: Incrementer\n");
  config.write("Robots/second/ZetaProducer.yaml", "offset: 100\n");
  Cognition first(config.paths());
  Cognition second(config.paths("", "second"));
  first.blackboard().get<FrameInfo>().cycle = 1;
  second.blackboard().get<FrameInfo>().cycle = 2;
  for (int i = 0; i < 3; ++i) first.runCycle();
  second.runCycle();
  EXPECT_EQ(first.blackboard().get<ToyA>().value, 3 + 1);
  EXPECT_EQ(second.blackboard().get<ToyA>().value, 100 + 2);
  EXPECT_EQ(first.blackboard().get<ToyPersistent>().increments, 3);
  EXPECT_EQ(second.blackboard().get<ToyPersistent>().increments, 1);
  EXPECT_NE(&first.blackboard().get<ToyA>(), &second.blackboard().get<ToyA>());
}

TEST(CycleSemantics, TimingIsMeasuredPerModule) {
  TempConfig config;
  config.write("Default/modules.yaml",
               "boundary: [FrameInfo]\nproviders:\n  ToyB: AlphaConsumer\n  ToyA: ZetaProducer\n");
  Cognition cognition(config.paths());
  for (int i = 0; i < 7; ++i) cognition.runCycle();
  ASSERT_EQ(cognition.timing().size(), 2U);
  for (const auto& t : cognition.timing()) {
    EXPECT_EQ(t.cycles, 7);
    EXPECT_GE(t.max_ms, t.meanMs());
    EXPECT_GE(t.total_ms, 0.0);
  }
  EXPECT_EQ(cognition.timing()[0].module, "ZetaProducer");
}

}  // namespace
}  // namespace cuefusion
