# crossing-dense-rendered (as crossing-dense): walk to robot 0's target zone (scenario.yaml: target 3.9, 0.0).
navigate:
  waypoints: [{x_m: 3.9, y_m: 0.0}]
  arrival_tolerance_m: 0.15
  speed_fraction: 1.0
head_scan:  # the defaults (Behavior/Options/HeadScan.h) plus a glance to the sides every 1.5 s
  glance_interval_s: 1.5  # alternating left / right at glance_yaw_rad (docs/navigation.md)
  crowded_glance_interval_s: 1.0  # while an obstacle is nearer than crowded_distance_m (1.5): fewer collisions, docs/results-navigation.md, Session 5
  speed_radps: 5.0  # the NAO's head joint is this fast (Sim2D HeadLimits); a glance takes 0.66 s
