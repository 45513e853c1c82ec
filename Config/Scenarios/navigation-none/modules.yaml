# navigation-none: experiment navigation policy -- no avoidance: no obstacle model, the walker goes straight at the target.
# Robot 0 runs this selection in the crossing-oracle scenario.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData]
providers:
  TrackedObstacles: off
  RobotPose: RobotPoseOracle
  MotionRequest: BehaviorControl
  HeadRequest: BehaviorControl
  ActivationGraph: BehaviorControl
  BehaviorStatus: BehaviorControl
  WalkRequest: PotentialFieldWalker
