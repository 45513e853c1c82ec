# crossing: walk to robot 0's target zone (scenario.yaml: target 3.9, 0.0).
navigate:
  waypoints: [{x_m: 3.9, y_m: 0.0}]
  arrival_tolerance_m: 0.15
  speed_fraction: 1.0
# No head_scan block: HeadScan's code defaults, which never glance (and survey +-1.8 rad while standing). The navigation scenes'
# glances (every 1.0-1.5 s) did not help the rendered pipeline (docs/results-navigation.md, Session 9).
