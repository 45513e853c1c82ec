min_range_m: 0.2
max_range_m: 1.5
left_axis_rad: 0.4363
right_axis_rad: -0.4363
cone_half_width_rad: 0.5236  # each cone hears within +-30 deg of its axis (ObstacleModel takes it from the percept)
both_tolerance_m: 0.15
blind_edge_tolerance_m: 0.005  # a reading this near min_range_m is the blind zone edge: only an upper bound (nearer echoes read as the minimum)
# Echoes of the field's known structure (FieldStructureProvider.yaml, seen from RobotPose) are
# not obstacles: the walker avoids the structure from the map, and a track made of the
# barrier's echo walks along with the robot (docs/fusion.md, "Sonar and the field's structure").
structure_echoes:
  enabled: true
  mount_forward_m: 0.05  # sensors in front of the body centre
  rays_per_cone: 31  # the cone searched every 2 deg
  tolerance_m: 0.1  # an echo no nearer than the structure minus this (+ 2 pose deviations) is the structure
  pose_deviations: 2.0
