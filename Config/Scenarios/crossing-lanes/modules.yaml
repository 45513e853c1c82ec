# crossing-lanes: safe navigation on oracle vision percepts and simulated sonar (the fused policy).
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
