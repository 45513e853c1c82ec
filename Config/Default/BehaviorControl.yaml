# BehaviorControl: the option graph Navigate -> SafeNavigateTo + HeadScan (docs/navigation.md).
navigate:
  waypoints: []          # field coordinates; scenarios set their own
  arrival_tolerance_m: 0.15
  speed_fraction: 1.0
  return_distance_m: 0.3  # finished but moved farther than this from the last waypoint: walk back (0: stay)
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
  refresh_after_s: 0.5  # a near track unseen this long is looked at (the stalest per metre first)
  min_target_s: 0.3  # keep looking at one track at least this long
  glance_interval_s: 0.0  # look to a side (alternating) this often; 0: never (navigation scenes: 1.5)
  crowded_glance_interval_s: 0.0  # while an obstacle is nearer than crowded_distance_m; 0: as glance_interval_s (navigation scenes: 1.0)
  crowded_distance_m: 1.5
  glance_yaw_rad: 1.8
  glance_hold_s: 0.3
  threat_horizon_s: 2.0  # a near track whose own path comes within threat_distance_m in this time is looked at first; 0: off
  threat_distance_m: 0.7
  survey_amplitude_rad: 1.8  # standing (no path to watch): the head surveys this far to either side (0: the walking sweep)
  survey_period_s: 6.0
