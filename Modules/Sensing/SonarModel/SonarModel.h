#pragma once
#include "Framework/Module.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Modeling/KnownFieldStructure.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Sensing/SonarObstaclePercept.h"

namespace cuefusion {

/// How SonarModel recognises echoes of the field's known structure (barrier, posts, nets;
/// the structure itself is KnownFieldStructure, shared with the walker).
struct StructureEchoParameters {
  bool enabled = true;
  double mount_forward_m = 0.05;  ///< the sensors sit this far in front of the centre
  int rays_per_cone = 31;         ///< the cone is searched for structure every 2 deg
  /// An echo no nearer than the structure in its cone minus this (sonar noise and the
  /// structure's extent) plus pose_deviations x RobotPose.deviation_m is the structure.
  double tolerance_m = 0.1;
  double pose_deviations = 2.0;
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("mount_forward_m", mount_forward_m);
    v("rays_per_cone", rays_per_cone);
    v("tolerance_m", tolerance_m);
    v("pose_deviations", pose_deviations);
  }
};

/// Parameters of SonarModel.
struct SonarModelParameters {
  double min_range_m = 0.2;       ///< nearer readings are ringing, not obstacles
  double max_range_m = 1.5;       ///< the paper trusts sonar up to 150 cm
  double left_axis_rad = 0.4363;  ///< 25 deg left of forward
  double right_axis_rad = -0.4363;
  double cone_half_width_rad = 0.5236;  ///< each sensor hears within +-30 deg of its axis
  double both_tolerance_m = 0.15;       ///< left and right within this: one obstacle ahead
  /// A reading within this of min_range_m is the blind zone's edge (nearer echoes read as the
  /// minimum): the distance is only an upper bound.
  double blind_edge_tolerance_m = 0.005;
  /// Echoes of the known field structure are not obstacles (the walker avoids the structure
  /// from the map already); needs a valid RobotPose, otherwise every echo counts.
  StructureEchoParameters structure_echoes;
  template <class V>
  void visit(V& v) {
    v("min_range_m", min_range_m);
    v("max_range_m", max_range_m);
    v("left_axis_rad", left_axis_rad);
    v("right_axis_rad", right_axis_rad);
    v("cone_half_width_rad", cone_half_width_rad);
    v("both_tolerance_m", both_tolerance_m);
    v("blind_edge_tolerance_m", blind_edge_tolerance_m);
    v("structure_echoes", structure_echoes);
  }
};

/// Scheme US: turns the two chest sonar readings into the nearest obstacle and its side, and
/// how far each cone is known to be empty. Echoes that the field's known structure explains
/// (seen from RobotPose) are not obstacles.
class SonarModel : public Module<SonarModelParameters> {
 public:
  Requires<SonarData> sonar{this};
  Requires<RobotPose> pose{this};
  Requires<KnownFieldStructure> field{this};
  Provides<SonarObstaclePercept> percept{this};

  void start(const ModuleContext& context) override;
  void update(SonarObstaclePercept& out);
  /// Readings rejected since start-up (NaN, out of range).
  [[nodiscard]] long rejectedTotal() const { return rejected_total_; }
  /// Echoes since start-up that the known field structure explained.
  [[nodiscard]] long structureEchoesTotal() const { return structure_echoes_total_; }

 private:
  bool accept(double distance_m, int& rejected) const;
  [[nodiscard]] double freeRange(double distance_m) const;
  /// The echo at distance_m of the sensor whose axis is axis_rad comes from known structure.
  [[nodiscard]] bool structureEcho(double distance_m, double axis_rad) const;
  long rejected_total_ = 0;
  long structure_echoes_total_ = 0;
};

}  // namespace cuefusion
