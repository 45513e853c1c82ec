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
      degree: 4
      coefficients: [1.090482163, 6.887996227, -1.167444319, 15.30183857, -8.247082991, -0.5690605212, 15.08141417, -16.00483068, -3.045839612, -0.3576058, 6.080340245, -9.169621966, -2.633323226, -0.5875593092, 0.01618865461]
      offset: -0.08581430486
      distance_range_m: [0.3382553508, 9.243845684]
      bearing_range_rad: [-0.4056858472, 0.4157380569]
      min_error: 0.001
      fit:
        train_rmse: 0.3657437714
        validation_rmse: 0.4592572446
        mean_abs_error: 0.1768940297
        samples: 539
    bearing:
      degree: 2
      coefficients: [-0.003201118969, 0.008208405258, -0.00499308402, 0.05880409661, -0.008489930016, 0.01050442155]
      offset: -0.0003285821996
      distance_range_m: [0.3382553508, 9.243845684]
      bearing_range_rad: [-0.4056858472, 0.4157380569]
      min_error: 0.001
      fit:
        train_rmse: 0.023004052
        validation_rmse: 0.02316840908
        mean_abs_error: 0.01980939694
        samples: 539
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
