# Learned by `cuefusion learn error-models`: expected absolute error of each scheme's
# distance (m) and bearing (rad) as a polynomial in the measured (d, bearing).
provenance:
  command: cuefusion learn error-models
  config_scenario: fusion-real
  percepts: real modules (SonarModel, ColorMap, MSERSIFTDetector)
  poses: 400
  seed: 1
schemes:
  us:
    distance:
      degree: 0
      coefficients: [0.01947549118]
      offset: -0.187909586
      distance_range_m: [0.2, 1.483268512]
      bearing_range_rad: [-0.4363, 0.4363]
      min_error: 0.001
      fit:
        train_rmse: 0.02521424581
        validation_rmse: 0.02533316423
        mean_abs_error: 0.01947549118
        samples: 263
  vc:
    distance:
      degree: 2
      coefficients: [2.233054772, 6.130595486, -0.2041381935, 4.227855716, -0.2631860363, 0.5181760287]
      offset: 0.02496133775
      distance_range_m: [0.3382553508, 13.43955834]
      bearing_range_rad: [-0.4123246713, 0.4157380569]
      min_error: 0.001
      fit:
        train_rmse: 0.4733822919
        validation_rmse: 0.5117297933
        mean_abs_error: 0.3353425042
        samples: 548
    bearing:
      degree: 3
      coefficients: [0.03549166472, 0.1184363293, -0.02895199331, 0.03357344126, -0.0969918428, 0.06150399869, -0.1090379074, -0.07076999297, 0.0623692152, -0.005005335316]
      offset: -0.0004198607816
      distance_range_m: [0.3382553508, 13.43955834]
      bearing_range_rad: [-0.4123246713, 0.4157380569]
      min_error: 0.001
      fit:
        train_rmse: 0.02410849047
        validation_rmse: 0.0250994812
        mean_abs_error: 0.02076608167
        samples: 548
  vm:
    distance:
      degree: 0
      coefficients: [0.1962760193]
      offset: -0.2061976608
      distance_range_m: [0.2105915057, 5.175643365]
      bearing_range_rad: [-0.5489121123, 0.4962346372]
      min_error: 0.001
      fit:
        train_rmse: 0.3240487317
        validation_rmse: 0.3259813283
        mean_abs_error: 0.1962760193
        samples: 478
    bearing:
      degree: 2
      coefficients: [0.002346609349, -0.005522591198, -0.005225908142, 0.03785235664, 7.281711469e-05, 0.0159062044]
      offset: 0.0007686348153
      distance_range_m: [0.2105915057, 5.175643365]
      bearing_range_rad: [-0.5489121123, 0.4962346372]
      min_error: 0.001
      fit:
        train_rmse: 0.01676512135
        validation_rmse: 0.01720540527
        mean_abs_error: 0.01456407561
        samples: 478
