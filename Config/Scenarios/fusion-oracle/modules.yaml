# fusion-oracle: the fusion experiments with VC and VM faked by PerceptOracle (ground truth
# plus configured noise; no images) and US from the simulated sonar. Only for when the real
# vision modules or their learned files are missing: results say so loudly.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData]
providers:
  SonarObstaclePercept: SonarModel
  ColorObstaclePercept: PerceptOracle
  FeatureObstaclePercept: PerceptOracle
