# crossing-dense-rendered (as crossing): robot 0 runs the whole pipeline on what Sim2D gives it: rendered 640x480 frames ->
# CameraMatrixProvider, ColorMap (VC), MSERSIFTDetector (VM, every frame); simulated sonar ->
# SonarModel (US); ObstacleModel fuses them; BehaviorControl -> PotentialFieldWalker walks.
# The pose comes from RobotPoseOracle (there is no self-locator yet).
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData, CameraImage, CameraInfo]
providers:
  CameraMatrix: CameraMatrixProvider
  SonarObstaclePercept: SonarModel
  ColorObstaclePercept: ColorMap
  FeatureObstaclePercept: MSERSIFTDetector
  TrackedObstacles: ObstacleModel
  RobotPose: RobotPoseOracle
  MotionRequest: BehaviorControl
  HeadRequest: BehaviorControl
  ActivationGraph: BehaviorControl
  BehaviorStatus: BehaviorControl
  WalkRequest: PotentialFieldWalker
