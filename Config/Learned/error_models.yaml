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
      degree: 4
      coefficients: [8.884479587, 16.56018369, 0.4747147158, -0.6230774406, 0.8384412398, 2.352309152, -7.392155856, -0.5897387798, 0.2820131713, 0.1287430238, 6.265956447, -0.6270793867, -1.135306818, -0.2521178644, -1.446976427]
      offset: 3.448450517
      distance_range_m: [0.7132309485, 30]
      bearing_range_rad: [-0.4266457254, 0.4389341213]
      min_error: 0.001
      fit:
        train_rmse: 0.8510360187
        validation_rmse: 0.8874056314
        mean_abs_error: 3.842810228
        samples: 432
    bearing:
      degree: 2
      coefficients: [0.001788750151, -0.01224385152, 0.003670179042, 0.03006288025, -0.002410681456, 0.009389440695]
      offset: -0.00259289797
      distance_range_m: [0.7132309485, 30]
      bearing_range_rad: [-0.4266457254, 0.4389341213]
      min_error: 0.001
      fit:
        train_rmse: 0.03843907561
        validation_rmse: 0.03885937918
        mean_abs_error: 0.03102607944
        samples: 432
