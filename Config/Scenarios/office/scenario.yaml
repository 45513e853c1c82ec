# office: a 6 x 5 m room with desks and cabinets; three robots wander, robot 0 walks from one
# corner to the other (straight, for now: the desks are in its way).
name: office
description: desks, cabinets and wandering robots in a room
seed: 1
duration_s: 45
location:
  field:
    length_m: 5.0
    width_m: 4.0
    border_m: 0.5
    center_circle_diameter_m: 1.0
    penalty_area_length_m: 0.8
    penalty_area_width_m: 2.2
    goal_area_length_m: 0.4
    goal_area_width_m: 1.4
    penalty_mark_distance_m: 1.0
  goals: false
  background_style: 1
ball: {enabled: false}
camera: {enabled: true, width_px: 640, height_px: 480}
lighting: {gain: 0.9, color_cast: [0.95, 1.0, 1.08], noise_sigma: 4.0}
obstacles:
  - {pose: [-0.8, 0.9, 0.0], size_m: [1.2, 0.6], height_m: 0.75, color_bgr: [70, 100, 150]}
  - {pose: [0.9, -0.7, 0.3], size_m: [1.0, 0.6], height_m: 0.75, color_bgr: [70, 100, 150]}
  - {pose: [2.6, 1.9, 0.0], size_m: [0.5, 0.4], height_m: 1.2, color_bgr: [120, 120, 120]}
  - {pose: [-2.2, -1.6, 0.0], size_m: [0.4, 0.4], height_m: 0.4, color_bgr: [40, 90, 170]}
robots:
  - id: 0
    team: red
    pose: [-2.4, -0.6, 0.4]
    controller: {type: go_to_target, speed_mps: 0.2}
    target: {x_m: 2.3, y_m: 1.0, radius_m: 0.3}
    cognition: true
  - id: 1
    team: blue
    pose: [0.0, 1.6, 0.0]
    controller: {type: random_walk, speed_range_mps: [0.05, 0.15], border_margin_m: 0.4}
  - id: 2
    team: red
    pose: [1.8, -1.6, 2.0]
    controller: {type: random_walk, speed_range_mps: [0.05, 0.15], border_margin_m: 0.4}
  - id: 3
    team: blue
    pose: [-1.0, -0.9, 0.0]
    controller:
      type: waypoints
      speed_mps: 0.15
      waypoints: [[-1.0, -0.9], [1.5, 0.4], [0.2, 1.7]]
predicates:
  - {type: reach_target, robot: 0}
  - {type: no_collision, robot: 0}
