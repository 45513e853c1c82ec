# navigation-fused: experiment navigation policy -- all schemes fused: US from SonarModel, VC and VM from PerceptOracle.
# Robot 0 runs this selection in the crossing-oracle scenario.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData]
providers:
  SonarObstaclePercept: SonarModel
  ColorObstaclePercept: PerceptOracle
  FeatureObstaclePercept: PerceptOracle
  TrackedObstacles: ObstacleModel
  RobotPose: RobotPoseOracle
  MotionRequest: BehaviorControl
  HeadRequest: BehaviorControl
  ActivationGraph: BehaviorControl
  BehaviorStatus: BehaviorControl
  WalkRequest: PotentialFieldWalker
