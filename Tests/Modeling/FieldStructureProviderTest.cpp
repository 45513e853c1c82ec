// FieldStructureProvider: the configured field structure reaches the blackboard as it was
// written, and measures that cannot be a field are named at start.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <limits>
#include <string>

#include "Framework/Error.h"
#include "Modules/Modeling/FieldStructureProvider/FieldStructureProvider.h"

namespace cuefusion {
namespace {

TEST(FieldStructureProvider, ProvidesTheConfiguredStructure) {
  FieldStructureProvider provider;
  provider.loadParameters(YAML::Load("barrier_half_x_m: 3.0\nbarrier_half_y_m: 2.5\n"
                                     "goal_line_half_x_m: 2.5\ngoal_half_width_m: 0.7\n"
                                     "goal_depth_m: 0.4\ngoal_post_radius_m: 0.04\n"),
                          "FieldStructureProvider.yaml");
  EXPECT_NO_THROW(provider.start(ModuleContext{}));
  KnownFieldStructure out;
  provider.update(out);
  EXPECT_EQ(out.barrier_half_x_m, 3.0);
  EXPECT_EQ(out.barrier_half_y_m, 2.5);
  EXPECT_EQ(out.goal_line_half_x_m, 2.5);
  EXPECT_EQ(out.goal_half_width_m, 0.7);
  EXPECT_EQ(out.goal_depth_m, 0.4);
  EXPECT_EQ(out.goal_post_radius_m, 0.04);
  // Unset keys are the SPL field's.
  FieldStructureProvider spl;
  spl.loadParameters(YAML::Load("{}"), "FieldStructureProvider.yaml");
  spl.update(out);
  EXPECT_EQ(out.barrier_half_x_m, 5.2);
  EXPECT_EQ(out.goal_line_half_x_m, 4.5);
}

/// The message start() throws for `structure`, or "" when it accepts it.
std::string startError(const KnownFieldStructure& structure) {
  FieldStructureProvider provider;
  provider.setParameters({structure});
  try {
    provider.start(ModuleContext{});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FieldStructureProvider, MeasuresThatCannotBeAFieldAreNamedAtStart) {
  EXPECT_EQ(startError({}), "");
  KnownFieldStructure s;
  s.goal_depth_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(startError(s).find("FieldStructureProvider goal_depth_m: nan"), std::string::npos)
      << startError(s);
  s = {};
  s.barrier_half_y_m = -3.7;
  EXPECT_NE(startError(s).find("barrier_half_y_m: -3.7"), std::string::npos) << startError(s);
  // The nets behind the goal line must stand inside the barrier, the posts within its width.
  s = {};
  s.goal_line_half_x_m = 4.8;
  EXPECT_NE(startError(s).find("goal_line_half_x_m: 4.8"), std::string::npos) << startError(s);
  s = {};
  s.goal_half_width_m = 3.7;
  EXPECT_NE(startError(s).find("goal_half_width_m: 3.7"), std::string::npos) << startError(s);
  // No barrier or no goals: nothing to hold the other against.
  s = {};
  s.barrier_half_x_m = 0.0;
  s.goal_line_half_x_m = 6.0;
  EXPECT_EQ(startError(s), "");
  s = {};
  s.goal_line_half_x_m = 0.0;
  s.goal_half_width_m = 5.0;
  EXPECT_EQ(startError(s), "");
}

}  // namespace
}  // namespace cuefusion
