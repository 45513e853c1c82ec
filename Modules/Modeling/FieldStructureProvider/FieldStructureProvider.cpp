#include "Modules/Modeling/FieldStructureProvider/FieldStructureProvider.h"

#include <cmath>
#include <string>

#include "Framework/Error.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void FieldStructureProvider::start(const ModuleContext& /*context*/) {
  const auto bad = [](const std::string& key, double value, const std::string& wanted) {
    throw Error("FieldStructureProvider " + key + ": " + std::to_string(value) + " (" + wanted +
                ")");
  };
  // Every key the parameters have, as visit() lists them.
  auto measure = [&bad](const char* key, const double& value) {
    if (!(value >= 0.0 && std::isfinite(value))) bad(key, value, "0 (none) or more, finite");
  };
  params.visit(measure);
  const KnownFieldStructure& f = params.structure;
  // The nets stand on the carpet: a goal beyond the barrier is a typo, not a field.
  if (f.goal_line_half_x_m > 0.0 && f.barrier_half_x_m > 0.0 &&
      f.goal_line_half_x_m + f.goal_depth_m > f.barrier_half_x_m)
    bad("goal_line_half_x_m", f.goal_line_half_x_m,
        "with goal_depth_m " + std::to_string(f.goal_depth_m) + ", inside barrier_half_x_m " +
            std::to_string(f.barrier_half_x_m));
  if (f.goal_line_half_x_m > 0.0 && f.barrier_half_y_m > 0.0 &&
      f.goal_half_width_m >= f.barrier_half_y_m)
    bad("goal_half_width_m", f.goal_half_width_m,
        "less than barrier_half_y_m " + std::to_string(f.barrier_half_y_m));
}

void FieldStructureProvider::update(KnownFieldStructure& out) const { out = params.structure; }

CUEFUSION_MODULE(FieldStructureProvider, "Modeling")

}  // namespace cuefusion
