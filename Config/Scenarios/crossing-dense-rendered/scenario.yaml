# crossing-dense-rendered: crossing-dense's robots, walkers and seeds (kept the same as
# Config/Scenarios/crossing-dense/scenario.yaml), but robot 0 renders its camera and runs the whole
# pipeline (ColorMap, MSERSIFTDetector, SonarModel, ObstacleModel) with the navigation head
# (glances). `cuefusion experiment camera-rates` measures here how often the rendered detectors
# find a robot in view, by distance: the rates PerceptOracle imitates in the navigation trials.
name: crossing-dense-rendered
description: crossing-dense on rendered frames with the whole pipeline (the camera-rates measurement)
seed: 1
duration_s: 60
camera: {enabled: true, width_px: 640, height_px: 480}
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
    pose: [-2.7, 0.9, -1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [-0.3, 0.3]}
  - id: 2
    team: red
    pose: [-1.9, -0.9, 1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [-0.3, 0.3]}
  - id: 3
    team: blue
    pose: [-1.1, 0.9, -1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [-0.3, 0.3]}
  - id: 4
    team: red
    pose: [-0.3, -0.9, 1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [-0.3, 0.3]}
  - id: 5
    team: blue
    pose: [0.5, 0.9, -1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [-0.3, 0.3]}
  - id: 6
    team: red
    pose: [1.3, -0.9, 1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [-0.3, 0.3]}
  - id: 7
    team: blue
    pose: [2.1, 0.9, -1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [-0.3, 0.3]}
  - id: 8
    team: red
    pose: [2.9, -0.9, 1.5708]
    controller: {type: random_walk, speed_range_mps: [0.1, 0.2], turn_rate_range_radps: [-0.3, 0.3]}
predicates:
  - {type: reach_target, robot: 0, by_s: 60}
  - {type: no_collision, robot: 0}
  - {type: min_clearance, robot: 0, min_m: 0.05}
