# office: desks and moving robots in a room (providers as in Default/).
boundary: [SonarData, FrameInfo, JointAngles, GroundTruth, OdometryData, CameraImage, CameraInfo]
