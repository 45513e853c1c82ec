#pragma once
#include "Framework/Module.h"
#include "Representations/Modeling/KnownFieldStructure.h"

namespace cuefusion {

/// Parameters of FieldStructureProvider: the field's structure, one key per measure.
struct FieldStructureProviderParameters {
  KnownFieldStructure structure;
  template <class V>
  void visit(V& v) {
    v("barrier_half_x_m", structure.barrier_half_x_m);
    v("barrier_half_y_m", structure.barrier_half_y_m);
    v("goal_line_half_x_m", structure.goal_line_half_x_m);
    v("goal_half_width_m", structure.goal_half_width_m);
    v("goal_depth_m", structure.goal_depth_m);
    v("goal_post_radius_m", structure.goal_post_radius_m);
  }
};

/// Provides the field's known structure from configuration, once for every module that needs
/// it (SonarModel's structure echoes, PotentialFieldWalker's walls and goals), as SPL teams
/// keep one field description per location.
class FieldStructureProvider : public Module<FieldStructureProviderParameters> {
 public:
  Provides<KnownFieldStructure> field{this};

  /// Checks the measures: finite, 0 or more, and the goals inside the barrier.
  void start(const ModuleContext& context) override;
  void update(KnownFieldStructure& out) const;
};

}  // namespace cuefusion
