# navigation-color: experiment navigation policy -- colour only (scheme VC, oracle percepts): ObstacleModel with VM and US off.
# Robot 0 runs this selection in the crossing-oracle scenario.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData]
providers:
  SonarObstaclePercept: off
  ColorObstaclePercept: PerceptOracle
  FeatureObstaclePercept: off
  TrackedObstacles: ObstacleModel
  RobotPose: RobotPoseOracle
  MotionRequest: BehaviorControl
  HeadRequest: BehaviorControl
  ActivationGraph: BehaviorControl
  BehaviorStatus: BehaviorControl
  WalkRequest: PotentialFieldWalker
