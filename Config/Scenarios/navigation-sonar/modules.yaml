# navigation-sonar: experiment navigation policy -- sonar only (scheme US): ObstacleModel with the vision percepts off.
# Robot 0 runs this selection in the crossing-oracle scenario.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData]
providers:
  SonarObstaclePercept: SonarModel
  ColorObstaclePercept: off
  FeatureObstaclePercept: off
  TrackedObstacles: ObstacleModel
  RobotPose: RobotPoseOracle
  MotionRequest: BehaviorControl
  HeadRequest: BehaviorControl
  ActivationGraph: BehaviorControl
  BehaviorStatus: BehaviorControl
  WalkRequest: PotentialFieldWalker
