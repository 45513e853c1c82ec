# match: every robot runs a cognition; camera percepts come from the oracle (fast, no images
# needed), sonar from SonarModel on the simulated readings.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData, CameraImage, CameraInfo]
providers:
  ColorObstaclePercept: PerceptOracle
  FeatureObstaclePercept: PerceptOracle
