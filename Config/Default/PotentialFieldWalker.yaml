# PotentialFieldWalker: potential-field navigation (docs/navigation.md). Distances between centres.
robot_radius_m: 0.15  # NAO footprint radius
obstacle_radius_m: 0.15  # tracked obstacles are robots of the same size
clearance_margin_m: 0.04  # wanted free space between the two footprints (0.06 before the velocity filter's growing contact distance, docs/results-navigation.md)
uncertainty_sigmas: 1.0  # times the covariance's major-axis std dev
max_uncertainty_inflation_m: 0.25  # cap for very uncertain tracks
approach_time_s: 0.8  # inflation = closing speed * this
max_obstacle_speed_mps: 0.4  # track velocities are clipped to this (robots walk)
velocity_sigmas: 1.0  # |v| reduced by this many of its std (a velocity within noise is none)
prediction_time_s: 3.0  # a moving obstacle blocks its path up to this far ahead
prediction_step_s: 0.4  # sampling of that swept path
min_track_updates: 5  # younger tracks are ignored (one-off false echoes; ObstacleModel confirms at 5)
slow_down_distance_m: 0.3  # attraction shrinks linearly inside this
arrival_distance_m: 0.04  # no translation nearer than this
influence_clearance_m: 0.5  # repulsion acts while the clearance is below this
repulsion_gain: 0.04  # Khatib gain: gain * (1/clearance - 1/influence)
max_repulsion: 4.0  # cap (attraction has magnitude 1)
detour_lookahead_m: 2.0  # clusters with a larger clearance are ignored
edge_offset_rad: 0.12  # aim this far beyond a blocking cluster's edge
release_clearance_m: 0.8  # forget a side when this far away (1.2 before session 9: fewer goals, docs/results-navigation.md)
max_detour_rad: 2.6  # never aim further from the target than this
safety_radius_m: 0.34  # centre distance below which the robot backs off
moving_safety_radius_m: 0.40  # the same for what may be moving (velocity or its std not ~0); 0.45 until session 21 (the old oracle's camera saw nothing nearer), 0.40 with the measured rates: fewer collisions, more goals (docs/results-navigation.md, Session 21)
back_off_mps: 0.15  # 0: stop instead of backing off
back_off_at_walk_limit: true  # back off as fast as the walk goes that way (forward 0.25 m/s): fewer collisions, docs/results-navigation.md, Session 21
stagnation_window_s: 2.5  # progress is judged over this time
stagnation_progress_m: 0.08  # less progress than this is stagnation
escape_duration_s: 2.0
escape_angle_rad: 1.1  # attraction rotated this far towards the escape side
max_forward_mps: 0.25
max_backward_mps: 0.15
max_sideways_mps: 0.15
max_turn_radps: 1.0
turn_gain: 1.0  # omega = gain * heading error of the walk direction
max_turn_share: 0.7  # of max_turn_radps, so that some translation is left
facing_time_constant_s: 0.5  # low-pass of the direction the body turns to
max_facing_offset_rad: 0.6  # body faces the walk direction at most this far from the target's; the rest is walked sideways
predicted_repulsion: true  # a moving obstacle repels from its predicted closest approach, not its position
velocity_filter: true  # walk velocity chosen among samples: near the field's, no predicted contact
vo_horizon_s: 3.0  # contacts predicted later than this cost nothing
vo_weight_s: 2.0  # penalty = weight * (1/time to contact - 1/horizon); distance in units of max_forward_mps; 1.0 until session 21 (2.0: fewer collisions, Session 21)
vo_margin_m: 0.06  # contact: footprints nearer than this (+ the track's uncertainty)
vo_directions: 24  # sampled directions, each at 1/3, 2/3 and all of the ellipse
vo_urgent_s: 1.5  # contact predicted sooner: no turning, all of the ellipse for walking
boundary_influence_m: 1.0  # the field's structure (FieldStructureProvider.yaml: carpet edges, posts, nets) nearer than this is a still obstacle just beyond it
vo_velocity_sigmas: 2.0  # the velocity filter's contact distance grows by this many velocity std per second predicted
vo_max_growth_mps: 0.2  # at most this (a walking robot's top speed)
stand_turn_radps: 0.0  # > 0: a standing robot turns on the spot towards the direction unseen longest (halves the contacts while standing in the oracle scenes; not adopted, docs/results-navigation.md Session 13)
stand_unseen_after_s: 2.0  # ... while that was unseen for more than this
