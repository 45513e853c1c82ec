# navigation-mser_sift: experiment navigation policy -- MSER-SIFT only (scheme VM, oracle percepts): ObstacleModel with VC and US off.
# Robot 0 runs this selection in the crossing-oracle scenario.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData]
providers:
  SonarObstaclePercept: off
  ColorObstaclePercept: off
  FeatureObstaclePercept: PerceptOracle
  TrackedObstacles: ObstacleModel
  RobotPose: RobotPoseOracle
  MotionRequest: BehaviorControl
  HeadRequest: BehaviorControl
  ActivationGraph: BehaviorControl
  BehaviorStatus: BehaviorControl
  WalkRequest: PotentialFieldWalker
