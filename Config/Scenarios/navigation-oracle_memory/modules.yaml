# navigation-oracle_memory: experiment navigation's upper bound for the tracker -- the walker
# and head of the fused policy on perfect knowledge of what the camera saw (ObstacleOracle with
# memory_s: every robot inside the camera's field of view in the last 3 s, predicted from its
# true position and velocity when it was last seen). Not one of the paper's policies; run it
# with --policies oracle_memory.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData]
providers:
  TrackedObstacles: ObstacleOracle
  RobotPose: RobotPoseOracle
  MotionRequest: BehaviorControl
  HeadRequest: BehaviorControl
  ActivationGraph: BehaviorControl
  BehaviorStatus: BehaviorControl
  WalkRequest: PotentialFieldWalker
