# Which module provides each representation (scenarios and robots override per entry).
# boundary: filled by the sensor boundary (Sim2D, a log replay or a robot adapter).
boundary: [SonarData]
providers:
  SonarObstaclePercept: SonarModel
  # No pose source unless a scenario names one (Sim2D: RobotPoseOracle); without a valid pose
  # SonarModel keeps every echo, those of the field's structure too.
  RobotPose: off
