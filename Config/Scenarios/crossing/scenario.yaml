# crossing: robot 0 crosses the field from its own goal area to the opponent's among five
# randomly walking robots, driven by its own cognition with the whole pipeline (modules.yaml).
name: crossing
description: robot 0 crosses the field among five random walkers
seed: 1
duration_s: 60
camera: {enabled: true, width_px: 640, height_px: 480}
lighting:
  gain: 1.0
  color_cast: [1.0, 1.0, 1.0]
  noise_sigma: 3.0
  changes:
    - {time_s: 30, gain: 0.8, color_cast: [1.05, 1.0, 0.95], noise_sigma: 4.0}
ball: {enabled: true, position_m: [0.5, 1.0]}
robots:
  - id: 0
    team: red
    pose: [-3.9, 0.0, 0.0]
    controller: {type: cognition}
    target: {x_m: 3.9, y_m: 0.0, radius_m: 0.3}
  - id: 1
    team: blue
    pose: [-1.5, 0.8, 1.2]
    controller: {type: random_walk, speed_range_mps: [0.05, 0.2], turn_rate_range_radps: [-0.6, 0.6]}
  - id: 2
    team: blue
    pose: [0.0, -0.6, 2.5]
    controller: {type: random_walk, speed_range_mps: [0.05, 0.2], turn_rate_range_radps: [-0.6, 0.6]}
  - id: 3
    team: blue
    pose: [1.2, 0.4, -2.0]
    controller: {type: random_walk, speed_range_mps: [0.05, 0.2], turn_rate_range_radps: [-0.6, 0.6]}
  - id: 4
    team: red
    pose: [2.4, -0.5, 3.0]
    controller: {type: random_walk, speed_range_mps: [0.05, 0.2], turn_rate_range_radps: [-0.6, 0.6]}
  - id: 5
    team: blue
    pose: [-0.5, 1.8, -1.0]
    controller: {type: random_walk, speed_range_mps: [0.05, 0.2], turn_rate_range_radps: [-0.6, 0.6]}
predicates:
  - {type: reach_target, robot: 0, by_s: 60}
  - {type: no_collision, robot: 0}
  - {type: min_clearance, robot: 0, min_m: 0.05}
