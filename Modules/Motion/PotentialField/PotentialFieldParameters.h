#pragma once

namespace cuefusion {

/// Tuning of the potential-field navigator (paper §4.3); the PotentialFieldWalker's
/// parameters. Distances are between centres unless named a clearance.
struct PotentialFieldParameters {
  // Geometry.
  double robot_radius_m = 0.15;      ///< NAO footprint radius
  double obstacle_radius_m = 0.15;   ///< tracked obstacles are robots of the same size
  double clearance_margin_m = 0.04;  ///< wanted free space between the two footprints
  // Inflation of an obstacle's radius (its uncertainty and its approach).
  double uncertainty_sigmas = 1.0;            ///< times the covariance's major-axis std dev
  double max_uncertainty_inflation_m = 0.25;  ///< cap for very uncertain tracks
  double approach_time_s = 0.8;               ///< inflation = closing speed * this
  double max_obstacle_speed_mps = 0.4;  ///< track velocities are clipped to this (robots walk)
  /// A track's velocity counts only by how far it stands out of its std: |v| is reduced by
  /// this many std (along v); a velocity within that of zero is treated as a still obstacle.
  double velocity_sigmas = 1.0;
  double prediction_time_s = 3.0;  ///< a moving obstacle blocks its path up to this far ahead
  double prediction_step_s = 0.4;  ///< sampling of that swept path
  int min_track_updates = 5;       ///< younger tracks are ignored (one-off false echoes)
  // Attraction and repulsion.
  double slow_down_distance_m = 0.3;   ///< attraction shrinks linearly inside this
  double arrival_distance_m = 0.04;    ///< no translation nearer than this
  double influence_clearance_m = 0.5;  ///< repulsion acts while the clearance is below this
  double repulsion_gain = 0.04;        ///< Khatib gain: gain * (1/clearance - 1/influence)
  double max_repulsion = 4.0;          ///< cap (attraction has magnitude 1)
  /// A moving obstacle repels from where it will be nearest to the robot (both at constant
  /// velocity, the robot at its attraction's velocity, within vo_horizon_s), not from where it
  /// is: the push is across the relative motion (off the walker's path), not straight away
  /// from the walker, which a walker coming at the robot would follow.
  bool predicted_repulsion = true;
  // Detour around obstacles in the way, with a committed side (hysteresis).
  double detour_lookahead_m = 2.0;   ///< clusters with a larger clearance are ignored
  double edge_offset_rad = 0.12;     ///< aim this far beyond a blocking cluster's edge
  double release_clearance_m = 0.8;  ///< forget a side when this far away
  double max_detour_rad = 2.6;       ///< never aim further from the target than this
  // Safety.
  double safety_radius_m = 0.34;  ///< centre distance below which the robot backs off
  /// The same for an obstacle that may be moving (velocity or its std not ~0; known still
  /// structure and robots known to stand keep safety_radius_m): backing off before a walker is
  /// nearer than the camera can see (its minimum range, 0.45 m) keeps it in view
  /// (docs/results-navigation.md).
  double moving_safety_radius_m = 0.45;
  double back_off_mps = 0.15;  ///< 0: stop instead of backing off
  /// Back off as fast as the walk goes in that direction (forward 0.25 m/s, backward and
  /// sideways 0.15) instead of at back_off_mps (0 still stops).
  bool back_off_at_walk_limit = false;
  // Escape from local minima.
  double stagnation_window_s = 2.5;     ///< progress is judged over this time
  double stagnation_progress_m = 0.08;  ///< less progress than this is stagnation
  double escape_duration_s = 2.0;
  double escape_angle_rad = 1.1;  ///< attraction rotated this far towards the escape side
  // Walking engine limits (elliptic in vx, vy and omega together).
  double max_forward_mps = 0.25;
  double max_backward_mps = 0.15;
  double max_sideways_mps = 0.15;
  double max_turn_radps = 1.0;
  double turn_gain = 1.0;               ///< omega = gain * heading error of the walk direction
  double max_turn_share = 0.7;          ///< of max_turn_radps, so that some translation is left
  double facing_time_constant_s = 0.5;  ///< low-pass of the direction the body turns to
  /// The body faces the walk direction, but at most this far from the target direction; the
  /// rest of a detour is walked sideways (the NAO walks omnidirectionally), so that it does
  /// not turn away from the target (and its sonars and path) for every detour.
  double max_facing_offset_rad = 0.6;
  // Velocity-obstacle filter: the walk velocity is chosen among sampled ones by its distance
  // to the field's velocity plus a penalty for a predicted contact (constant velocities).
  bool velocity_filter = true;  ///< false: the field's velocity as it is
  double vo_horizon_s = 3.0;    ///< contacts predicted later than this cost nothing
  double vo_weight_s = 1.0;     ///< penalty = weight * (1/time to contact - 1/horizon)
  double vo_margin_m = 0.06;    ///< contact: footprints nearer than this (+ uncertainty)
  int vo_directions = 24;       ///< sampled walk directions (each at 3 speeds)
  /// The field's known structure (KnownFieldStructure) is an obstacle too: the point of each
  /// carpet edge, goal post and net side nearest the robot, if nearer than this, is a still
  /// obstacle just beyond it, so that the robot is not herded into the barrier or a goal.
  double boundary_influence_m = 1.0;
  double vo_urgent_s = 1.5;  ///< contact predicted sooner: no turning (all the ellipse to walk)
  /// A track's velocity std (major axis) times this is how fast its contact distance grows
  /// with prediction time (0: velocities are taken as certain), at most vo_max_growth_mps:
  /// an uncertain walker may be anywhere its possible velocities take it, not only where
  /// its mean velocity does.
  double vo_velocity_sigmas = 2.0;
  double vo_max_growth_mps = 0.2;  ///< a walking robot's top speed (the walkers': 0.2 m/s)
  /// A robot that stands and has nothing to evade turns on the spot at this rate towards the
  /// direction unseen longest (TrackedObstacles::direction_unseen_s), while that is unseen for
  /// more than stand_unseen_after_s (no direction ages known: it keeps turning), so that its
  /// camera and sonars look all around and no walker comes unseen from behind; 0: it stands.
  double stand_turn_radps = 0.0;
  double stand_unseen_after_s = 2.0;

  template <class V>
  void visit(V& v) {
    v("robot_radius_m", robot_radius_m);
    v("obstacle_radius_m", obstacle_radius_m);
    v("clearance_margin_m", clearance_margin_m);
    v("uncertainty_sigmas", uncertainty_sigmas);
    v("max_uncertainty_inflation_m", max_uncertainty_inflation_m);
    v("approach_time_s", approach_time_s);
    v("max_obstacle_speed_mps", max_obstacle_speed_mps);
    v("velocity_sigmas", velocity_sigmas);
    v("prediction_time_s", prediction_time_s);
    v("prediction_step_s", prediction_step_s);
    v("min_track_updates", min_track_updates);
    v("slow_down_distance_m", slow_down_distance_m);
    v("arrival_distance_m", arrival_distance_m);
    v("influence_clearance_m", influence_clearance_m);
    v("repulsion_gain", repulsion_gain);
    v("max_repulsion", max_repulsion);
    v("predicted_repulsion", predicted_repulsion);
    v("detour_lookahead_m", detour_lookahead_m);
    v("edge_offset_rad", edge_offset_rad);
    v("release_clearance_m", release_clearance_m);
    v("max_detour_rad", max_detour_rad);
    v("safety_radius_m", safety_radius_m);
    v("moving_safety_radius_m", moving_safety_radius_m);
    v("back_off_mps", back_off_mps);
    v("back_off_at_walk_limit", back_off_at_walk_limit);
    v("stagnation_window_s", stagnation_window_s);
    v("stagnation_progress_m", stagnation_progress_m);
    v("escape_duration_s", escape_duration_s);
    v("escape_angle_rad", escape_angle_rad);
    v("max_forward_mps", max_forward_mps);
    v("max_backward_mps", max_backward_mps);
    v("max_sideways_mps", max_sideways_mps);
    v("max_turn_radps", max_turn_radps);
    v("turn_gain", turn_gain);
    v("max_turn_share", max_turn_share);
    v("facing_time_constant_s", facing_time_constant_s);
    v("max_facing_offset_rad", max_facing_offset_rad);
    v("velocity_filter", velocity_filter);
    v("vo_horizon_s", vo_horizon_s);
    v("vo_weight_s", vo_weight_s);
    v("vo_margin_m", vo_margin_m);
    v("vo_directions", vo_directions);
    v("vo_urgent_s", vo_urgent_s);
    v("vo_velocity_sigmas", vo_velocity_sigmas);
    v("vo_max_growth_mps", vo_max_growth_mps);
    v("stand_turn_radps", stand_turn_radps);
    v("stand_unseen_after_s", stand_unseen_after_s);
    v("boundary_influence_m", boundary_influence_m);
  }
};

}  // namespace cuefusion
