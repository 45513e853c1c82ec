# training: vision learning scene (providers as in Default/).
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData, CameraImage, CameraInfo]
