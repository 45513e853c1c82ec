# crossing: robot 0 crosses the field among moving robots (providers as in Default/).
# boundary: what Sim2D fills for each robot's cognition.
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData, CameraImage, CameraInfo]
