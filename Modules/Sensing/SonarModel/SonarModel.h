#pragma once
#include "Framework/Module.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Sensing/SonarObstaclePercept.h"

namespace cuefusion {

/// Parameters of SonarModel.
struct SonarModelParameters {
  double min_range_m = 0.2;       ///< nearer readings are ringing, not obstacles
  double max_range_m = 1.5;       ///< the paper trusts sonar up to 150 cm
  double left_axis_rad = 0.4363;  ///< 25 deg left of forward
  double right_axis_rad = -0.4363;
  double both_tolerance_m = 0.15;  ///< left and right within this: one obstacle ahead
  /// A reading within this of min_range_m is the blind zone's edge (nearer echoes read as the
  /// minimum): the distance is only an upper bound.
  double blind_edge_tolerance_m = 0.005;
  template <class V>
  void visit(V& v) {
    v("min_range_m", min_range_m);
    v("max_range_m", max_range_m);
    v("left_axis_rad", left_axis_rad);
    v("right_axis_rad", right_axis_rad);
    v("both_tolerance_m", both_tolerance_m);
    v("blind_edge_tolerance_m", blind_edge_tolerance_m);
  }
};

/// Scheme US: turns the two chest sonar readings into the nearest obstacle and its side, and
/// how far each cone is known to be empty.
class SonarModel : public Module<SonarModelParameters> {
 public:
  Requires<SonarData> sonar{this};
  Provides<SonarObstaclePercept> percept{this};

  void update(SonarObstaclePercept& out);
  /// Readings rejected since start-up (NaN, out of range).
  [[nodiscard]] long rejectedTotal() const { return rejected_total_; }

 private:
  bool accept(double distance_m, int& rejected) const;
  [[nodiscard]] double freeRange(double distance_m) const;
  long rejected_total_ = 0;
};

}  // namespace cuefusion
