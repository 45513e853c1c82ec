// Scheduling from declared inputs and outputs, and every scheduler error's message.
#include <gtest/gtest.h>

#include <algorithm>

#include "Framework/Cognition.h"
#include "Framework/Error.h"
#include "Tests/Framework/ToyModules.h"
#include "Tests/Support/TempConfig.h"

namespace cuefusion {
namespace {

using test::TempConfig;

std::string scheduleError(const TempConfig& config, const std::string& scenario = "") {
  try {
    Cognition cognition(config.paths(scenario));
  } catch (const ScheduleError& e) {
    return e.what();
  }
  return "";
}

std::ptrdiff_t position(const std::vector<std::string>& order, const std::string& name) {
  return std::find(order.begin(), order.end(), name) - order.begin();
}

TEST(Scheduler, OrdersProvidersBeforeConsumersRegardlessOfNames) {
  TempConfig config;
  config.write("Default/modules.yaml",
               "boundary: [FrameInfo]\nproviders:\n  ToyB: AlphaConsumer\n  ToyA: ZetaProducer\n");
  Cognition cognition(config.paths());
  const auto order = cognition.order();
  ASSERT_EQ(order.size(), 2U);
  EXPECT_LT(position(order, "ZetaProducer"), position(order, "AlphaConsumer"));
  cognition.blackboard().get<FrameInfo>().cycle = 4;
  cognition.runCycle();
  EXPECT_EQ(cognition.blackboard().get<ToyA>().value, 3 + 4);
  EXPECT_EQ(cognition.blackboard().get<ToyB>().value, 70);
}

TEST(Scheduler, PullsInTheOnlyProviderOfARequiredRepresentation) {
  TempConfig config;
  // ToyA has two providers, so it must be named; ToyB's only provider is found by default.
  config.write("Default/modules.yaml",
               "boundary: [FrameInfo]\nproviders:\n  ToyB: default\n  ToyA: ZetaProducer\n");
  Cognition cognition(config.paths());
  EXPECT_EQ(cognition.order(), (std::vector<std::string>{"ZetaProducer", "AlphaConsumer"}));
}

TEST(Scheduler, ReportsACycleWithItsPath) {
  TempConfig config;
  config.write("Default/modules.yaml", "providers:\n  ToyCycleP: CycleFirst\n");
  const std::string error = scheduleError(config);
  EXPECT_NE(error.find("cycle"), std::string::npos) << error;
  EXPECT_NE(error.find("CycleFirst -> CycleSecond -> CycleFirst"), std::string::npos) << error;
}

TEST(Scheduler, ReportsAMissingProviderAndWhoRequiresIt) {
  TempConfig config;
  config.write("Default/modules.yaml", "providers:\n  ToyOrphanResult: OrphanConsumer\n");
  const std::string error = scheduleError(config);
  EXPECT_NE(error.find("missing provider"), std::string::npos) << error;
  EXPECT_NE(error.find("'ToyOrphan'"), std::string::npos) << error;
  EXPECT_NE(error.find("OrphanConsumer"), std::string::npos) << error;
}

TEST(Scheduler, ReportsTwoProvidersForOneRepresentation) {
  TempConfig config;
  const auto file = config.write("Default/modules.yaml",
                                 "providers:\n  ToyA: ZetaProducer\n  ToyA: OtherProducer\n");
  const std::string error = scheduleError(config);
  EXPECT_NE(error.find("two providers for representation 'ToyA'"), std::string::npos) << error;
  EXPECT_NE(error.find(file.string() + ":3"), std::string::npos) << error;
}

TEST(Scheduler, ReportsAmbiguousDefault) {
  TempConfig config;
  config.write("Default/modules.yaml", "providers:\n  ToyA: default\n");
  const std::string error = scheduleError(config);
  EXPECT_NE(error.find("choose one of: OtherProducer, ZetaProducer"), std::string::npos) << error;
}

TEST(Scheduler, ReportsUnknownModuleWithTheValidProviders) {
  TempConfig config;
  const auto file = config.write("Default/modules.yaml", "providers:\n  ToyA: ZetaProducr\n");
  const std::string error = scheduleError(config);
  EXPECT_NE(error.find(file.string() + ":2"), std::string::npos) << error;
  EXPECT_NE(error.find("unknown module 'ZetaProducr'"), std::string::npos) << error;
  EXPECT_NE(error.find("OtherProducer, ZetaProducer"), std::string::npos) << error;
}

TEST(Scheduler, ReportsUnknownRepresentation) {
  TempConfig config;
  config.write("Default/modules.yaml", "providers:\n  ToyZ: ZetaProducer\n");
  EXPECT_NE(scheduleError(config).find("unknown representation 'ToyZ'"), std::string::npos);
}

TEST(Scheduler, ReportsAModuleThatDoesNotProvideTheRepresentation) {
  TempConfig config;
  config.write("Default/modules.yaml", "providers:\n  ToyA: AlphaConsumer\n");
  EXPECT_NE(scheduleError(config).find("does not provide 'ToyA'"), std::string::npos);
}

TEST(Scheduler, OffRepresentationsStayEmptyAndSatisfyConsumers) {
  TempConfig config;
  config.write("Default/modules.yaml", "providers:\n  ToyB: AlphaConsumer\n  ToyA: off\n");
  Cognition cognition(config.paths());
  EXPECT_EQ(cognition.order(), std::vector<std::string>{"AlphaConsumer"});
  cognition.runCycle();
  EXPECT_EQ(cognition.blackboard().get<ToyB>().value, 0);
}

TEST(Scheduler, ScenarioOverridesDefaultSelectionPerRepresentation) {
  TempConfig config;
  config.write("Default/modules.yaml",
               "boundary: [FrameInfo]\nproviders:\n  ToyB: AlphaConsumer\n  ToyA: ZetaProducer\n");
  config.write("Scenarios/other/modules.yaml", "providers:\n  ToyA: OtherProducer\n");
  Cognition cognition(config.paths("other"));
  cognition.runCycle();
  EXPECT_EQ(cognition.blackboard().get<ToyB>().value, -10);
}

TEST(Scheduler, UnknownScenarioIsAConfigError) {
  TempConfig config;
  config.write("Default/modules.yaml", "providers:\n  ToyA: ZetaProducer\n");
  EXPECT_THROW(Cognition(config.paths("nonexistent")), ConfigError);
}

}  // namespace
}  // namespace cuefusion
