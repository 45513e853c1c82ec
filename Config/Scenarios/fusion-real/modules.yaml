# fusion-real: the fusion experiments (learn error-models, experiment h2 / table5) on the real
# perception modules: rendered frames -> ColorMap (VC), MSERSIFTDetector (VM), simulated
# sonar -> SonarModel (US). ObstacleModel is run by the experiments themselves, one fresh
# instance per episode, on these percepts.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData, CameraImage, CameraInfo]
providers:
  CameraMatrix: CameraMatrixProvider
  SonarObstaclePercept: SonarModel
  ColorObstaclePercept: ColorMap
  FeatureObstaclePercept: MSERSIFTDetector
