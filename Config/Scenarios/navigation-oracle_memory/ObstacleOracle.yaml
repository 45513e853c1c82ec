# ObstacleOracle for navigation-oracle_memory: the defaults, with a memory of what the camera saw.
range_m: 4.0
position_noise_m: 0.0
velocity_noise_mps: 0.0
min_reported_position_std_m: 0.01
min_reported_velocity_std_mps: 0.01
memory_s: 3.0  # what the camera saw in the last 3 s, predicted from its true state then (docs/results-navigation.md, Session 7)
camera_half_fov_rad: 0.42
camera_min_range_m: 0.45  # memory_s > 0: nearer, the camera does not see (the rendered camera's near edge; the bound keeps it flat)
seed: 1
direction_sectors: 36  # direction_unseen_s: memory_s 0 knows every direction (all 0), else what the camera looked at
direction_unseen_cap_s: 30.0
