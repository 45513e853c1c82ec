#pragma once
// SPL field geometry (a Location config: the 2010-era 6 x 4 m field is a different instance).

namespace cuefusion::sim2d {

/// Field measures in metres; field frame origin at the centre, x towards the opponent goal.
struct FieldDimensions {
  double length_m = 9.0;  ///< play area (between the goal lines)
  double width_m = 6.0;
  double border_m = 0.7;  ///< carpet beyond the lines (10.4 x 7.4 m carpet)
  double line_width_m = 0.05;
  double center_circle_diameter_m = 1.5;
  double penalty_area_length_m = 1.65;
  double penalty_area_width_m = 4.0;
  double goal_area_length_m = 0.6;
  double goal_area_width_m = 2.2;
  double penalty_mark_distance_m = 1.3;  ///< from the goal line
  double goal_width_m = 1.5;             ///< between the posts' centres
  double goal_post_diameter_m = 0.1;
  double goal_height_m = 0.8;
  double goal_depth_m = 0.5;
  double barrier_height_m = 0.3;  ///< walls around the carpet

  template <class V>
  void visit(V& v) {
    v("length_m", length_m);
    v("width_m", width_m);
    v("border_m", border_m);
    v("line_width_m", line_width_m);
    v("center_circle_diameter_m", center_circle_diameter_m);
    v("penalty_area_length_m", penalty_area_length_m);
    v("penalty_area_width_m", penalty_area_width_m);
    v("goal_area_length_m", goal_area_length_m);
    v("goal_area_width_m", goal_area_width_m);
    v("penalty_mark_distance_m", penalty_mark_distance_m);
    v("goal_width_m", goal_width_m);
    v("goal_post_diameter_m", goal_post_diameter_m);
    v("goal_height_m", goal_height_m);
    v("goal_depth_m", goal_depth_m);
    v("barrier_height_m", barrier_height_m);
  }
};

}  // namespace cuefusion::sim2d
