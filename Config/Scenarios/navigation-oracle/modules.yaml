# navigation-oracle: experiment navigation's upper bound -- the walker and head of the fused
# policy on perfect obstacle knowledge (ObstacleOracle: every obstacle within 4 m, true position
# and velocity, seen or not). Not one of the paper's policies; run it with --policies oracle.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData]
providers:
  TrackedObstacles: ObstacleOracle
  RobotPose: RobotPoseOracle
  MotionRequest: BehaviorControl
  HeadRequest: BehaviorControl
  ActivationGraph: BehaviorControl
  BehaviorStatus: BehaviorControl
  WalkRequest: PotentialFieldWalker
