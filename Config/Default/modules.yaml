# Which module provides each representation (scenarios and robots override per entry).
# boundary: filled by the sensor boundary (Sim2D, a log replay or a robot adapter).
boundary: [SonarData]
providers:
  SonarObstaclePercept: SonarModel
