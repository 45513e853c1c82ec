# navigation-sonar: ObstacleModel with the error models learned on PerceptOracle's VC and VM (the
# percepts this scenario uses): `cuefusion learn error-models --scenario fusion-oracle --seed 1
# --out Config/Learned/error_models_oracle.yaml`. Otherwise as Config/Default/ObstacleModel.yaml.
error_models_file: error_models_oracle.yaml
stale_time_s: 1.0  # this long in a sensor's view without being seen: removed
unobserved_stale_time_s: 2.0  # outside every sensor's view: predicted this long (1.5 before session 18; 4 s: fewer goals, docs/results-navigation.md)
near_memory_distance_m: 0.8  # nearer than this (a 0.2 m/s walker reaches contact within 2.5 s) ...
near_unobserved_stale_time_s: 5.0  # ... predicted this long outside every view: fewer collisions beside the robot, docs/results-navigation.md, Session 11
tentative_stale_time_s: 0.3  # tracks with fewer than confirmed_updates: removed after this unseen
confirmed_updates: 5
reacquire_after_s: 2.0  # seen again after this long: the velocity restarts at 0 (0.5 before session 18: velocities kept across the head's glances, docs/results-navigation.md)
camera_half_fov_rad: 0.42  # horizontal, around the head yaw
camera_range_m: 4.0
camera_min_range_m: 0.45  # nearer, PerceptOracle (the rendered rates, experiment camera-rates) finds robots less often (VC 50-60 %, VM 6-31 %): not missed there; 0.35 and 0.3 change nothing (session 20)
camera_near_edge_sigmas: 2.0  # the camera misses a track only if 2 stds of it lie beyond its near edge: one tracked just beyond may be nearer (docs/results-navigation.md, Session 19)
sonar_range_m: 1.2
max_tracks: 16
min_updates: 2
acceleration_std_mps2: 0.05  # Sim2D walkers: constant speed and turn rate per segment, so v x omega <= 0.2 x 0.3 = 0.06 m/s^2 (0.2 before session 6; docs/results-navigation.md)
odometry_noise_fraction: 0.05
initial_velocity_std_mps: 0.15  # walkers here move at <= 0.2 m/s
max_speed_mps: 0.5  # walking NAOs are slower
grouping_gate: 2.0
association_gate: 9.21
association_max_jump_m: 0.3  # also: at most this + the gate x measurement std + plausible speed x time unseen away
abs_error_to_std: 1.2533
robot_velocity_inflation_s: 0.1
obstacle_velocity_inflation_s: 0.1
sonar_range_update: true  # a sonar echo no camera grouped with updates a track's range only (EKF)
sonar_range_gate: 6.63  # chi^2 (1 dof, 99 %) of the echo's range against the track
max_distance_m: 8.0
min_distance_m: 0.2  # nearer after the bias is removed: inside the robot, dropped and counted
upper_bound_min_distance_m: 0.3  # a camera distance that is only an upper bound: uniform from touching (0.3) to the bound
temporal_cues: true
temporal_history_s: 3.0
temporal_min_baseline_m: 0.1
temporal_min_parallax_rad: 0.01
temporal_min_parallax_sigmas: 3.0  # parallax must stand out of bearing + odometry rotation noise
temporal_gate: 6.63  # chi^2 (1 dof, 99 %) of Eq. 4's distance against the track
plausible_speed_mps: 0.5  # faster bootstrapped velocities are rejected
fix_decorrelation_s: 0.5  # Eq. 4 fixes closer than this count as one
velocity_bootstrap_min_dt_s: 0.5
assumed_velocity_std_mps: 0.02
temporal_motion_from_filter: true  # Eq. 4 takes the obstacle's motion from the filter (false: assumed still until bootstrapped, the paper; docs/fusion.md)
fusion_weight_exponent: 2.0
direction_sectors: 36  # TrackedObstacles.direction_unseen_s: how long each 10-degree sector around the robot went unlooked at (0: not reported)
direction_unseen_cap_s: 30.0
