# match: two teams of five on the SPL field with scripted and waypoint motions; every robot
# runs its own cognition (percepts from PerceptOracle), so with cameras on ten frames are
# rendered per cycle (the Sim2D camera benchmark).
name: match
description: two teams of five, scripted and waypoint motions, ten cognitions
seed: 1
duration_s: 60
camera: {enabled: true, width_px: 640, height_px: 480}
ball: {enabled: true, position_m: [0.0, 0.0], velocity_mps: [0.4, 0.3]}
robots:
  - id: 0
    team: red
    pose: [-4.3, 0.0, 0.0]
    cognition: true
    controller:
      type: scripted
      speed_mps: 0.1
      script:
        - {time_s: 5, x_m: -4.3, y_m: 0.5, rotation_rad: 0.0}
        - {time_s: 15, x_m: -4.3, y_m: -0.5, rotation_rad: 0.0}
        - {time_s: 30, x_m: -4.3, y_m: 0.0, rotation_rad: 0.0}
  - id: 1
    team: red
    pose: [-2.5, -1.5, 0.0]
    cognition: true
    controller:
      type: waypoints
      speed_mps: 0.2
      waypoints: [[-2.5, -1.5], [-1.0, -1.5], [-1.0, 1.5], [-2.5, 1.5]]
  - id: 2
    team: red
    pose: [-2.0, 1.0, 0.5]
    cognition: true
    controller:
      type: waypoints
      speed_mps: 0.2
      waypoints: [[-2.0, 1.0], [0.0, 2.2], [1.5, 1.0], [-0.5, 0.3]]
  - id: 3
    team: red
    pose: [-1.0, 0.0, 0.0]
    cognition: true
    controller:
      type: scripted
      speed_mps: 0.22
      script:
        - {time_s: 1, x_m: -0.3, y_m: 0.0, rotation_rad: 0.0}
        - {time_s: 10, x_m: 1.2, y_m: 0.8, rotation_rad: 0.5}
        - {time_s: 25, x_m: -3.0, y_m: 3.2, rotation_rad: -1.5708, teleport: true}
        - {time_s: 40, x_m: -1.0, y_m: 1.0, rotation_rad: 0.0}
  - id: 4
    team: red
    pose: [-1.5, -2.5, 0.3]
    cognition: true
    controller:
      type: waypoints
      speed_mps: 0.18
      waypoints: [[-1.5, -2.5], [1.0, -2.0], [2.5, -0.5], [0.0, -1.0]]
  - id: 5
    team: blue
    pose: [4.3, 0.0, 3.1416]
    cognition: true
    controller:
      type: scripted
      speed_mps: 0.1
      script:
        - {time_s: 6, x_m: 4.3, y_m: -0.4, rotation_rad: 3.1416}
        - {time_s: 18, x_m: 4.3, y_m: 0.4, rotation_rad: 3.1416}
  - id: 6
    team: blue
    pose: [2.5, 1.5, 3.1416]
    cognition: true
    controller:
      type: waypoints
      speed_mps: 0.2
      waypoints: [[2.5, 1.5], [1.0, 1.5], [1.0, -1.5], [2.5, -1.5]]
  - id: 7
    team: blue
    pose: [2.0, -1.0, 2.6]
    cognition: true
    controller:
      type: waypoints
      speed_mps: 0.2
      waypoints: [[2.0, -1.0], [0.0, -2.2], [-1.5, -1.0], [0.5, -0.3]]
  - id: 8
    team: blue
    pose: [1.0, 0.0, 3.1416]
    cognition: true
    controller:
      type: scripted
      speed_mps: 0.22
      script:
        - {time_s: 1, x_m: 0.3, y_m: 0.0, rotation_rad: 3.1416}
        - {time_s: 12, x_m: -1.2, y_m: -0.8, rotation_rad: -2.6}
        - {time_s: 30, x_m: 1.0, y_m: 0.5, rotation_rad: 3.1416}
  - id: 9
    team: blue
    pose: [1.5, 2.5, -2.8]
    cognition: true
    controller:
      type: waypoints
      speed_mps: 0.18
      waypoints: [[1.5, 2.5], [-1.0, 2.0], [-2.5, 0.5], [0.0, 1.0]]
predicates:
  - {type: no_collision, robot: 0}
  - {type: no_collision, robot: 5}
