# training: robots standing at known places around robot 0, the camera robot. The vision
# learners place robot 0 (and the others) through poses with Simulator::setRobotPose and
# render frames with ground truth and masks with Simulator::renderCamera.
name: training
description: robots at known places for learning the colour map and feature databases
seed: 1
duration_s: 5
camera: {enabled: true, width_px: 640, height_px: 480}
ball: {enabled: true, position_m: [1.0, -0.4]}
obstacles:
  - {pose: [3.0, -2.6, 0.0], size_m: [0.8, 0.5], height_m: 0.7, color_bgr: [60, 90, 130]}
robots:
  - {id: 0, team: red, pose: [0.0, 0.0, 0.0]}
  - {id: 1, team: blue, pose: [1.0, 0.3, 3.1416]}
  - {id: 2, team: red, pose: [1.8, -0.8, 1.5708]}
  - {id: 3, team: blue, pose: [2.6, 0.9, 0.0]}
  - {id: 4, team: red, pose: [3.5, -0.2, -2.3]}
  - {id: 5, team: blue, pose: [1.4, 1.3, -0.8]}
  - {id: 6, team: red, pose: [4.0, 1.6, 2.4]}
  - {id: 7, team: blue, pose: [0.7, -1.1, 0.9]}
