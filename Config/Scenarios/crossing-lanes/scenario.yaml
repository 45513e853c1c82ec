# crossing-lanes: robot 0 crosses the field from (-3.9, 0) to (3.9, 0) while eight walkers cross
# its line on straight lanes (turn rate 0), every 0.8 m along it, alternately from the left and
# the right, at random speeds in 0.1-0.2 m/s (new speed every 1-4 s): each starts as far from
# the line (at most 3 m) as a 0.15 m/s walker covers by the time a straight-walking robot
# (0.25 m/s) passes its lane, so their timing against the robot is random. Unlike
# crossing-dense, the walkers do not wander: where they go is predictable from their motion.
# They turn back at the carpet's border and cross again. Added as the second navigation scene
# (docs/results-navigation.md); crossing-dense stays the default.
name: crossing-lanes
description: robot 0 crosses the field through eight walkers crossing its path on straight lanes
seed: 1
duration_s: 60
camera: {enabled: false, width_px: 640, height_px: 480}
lighting:
  gain: 1.0
  color_cast: [1.0, 1.0, 1.0]
  noise_sigma: 3.0
ball: {enabled: false, position_m: [0.5, 1.0]}
robots:
  - id: 0
    team: red
    pose: [-3.9, 0.0, 0.0]
    controller: {type: cognition}
    target: {x_m: 3.9, y_m: 0.0, radius_m: 0.3}
    cognition: true
  - id: 1
    team: blue
    pose: [-2.7, 0.72, -1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [0.0, 0.0]}
  - id: 2
    team: red
    pose: [-1.9, -1.20, 1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [0.0, 0.0]}
  - id: 3
    team: blue
    pose: [-1.1, 1.68, -1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [0.0, 0.0]}
  - id: 4
    team: red
    pose: [-0.3, -2.16, 1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [0.0, 0.0]}
  - id: 5
    team: blue
    pose: [0.5, 2.64, -1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [0.0, 0.0]}
  - id: 6
    team: red
    pose: [1.3, -3.00, 1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [0.0, 0.0]}
  - id: 7
    team: blue
    pose: [2.1, 3.00, -1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [0.0, 0.0]}
  - id: 8
    team: red
    pose: [2.9, -3.00, 1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [0.0, 0.0]}
predicates:
  - {type: reach_target, robot: 0, by_s: 60}
  - {type: no_collision, robot: 0}
  - {type: min_clearance, robot: 0, min_m: 0.05}
