# BehaviorControl: the option graph Navigate -> SafeNavigateTo + HeadScan (docs/navigation.md).
navigate:
  waypoints: []          # field coordinates; scenarios set their own
  arrival_tolerance_m: 0.15
  speed_fraction: 1.0
head_scan:
  sweep_amplitude_rad: 0.5
  sweep_period_s: 3.0
  max_yaw_rad: 1.0
  pitch_rad: 0.35
  speed_radps: 2.0
  near_obstacle_m: 1.2
  release_obstacle_m: 1.5
  min_look_s: 0.5
  side_offset_rad: 0.25
  look_max_yaw_rad: 2.0  # while looking at a near obstacle (it may be beside the robot)
