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
      coefficients: [0.01705692726]
      offset: -0.1897915621
      distance_range_m: [0.2, 1.483268512]
      bearing_range_rad: [-0.4363, 0.4363]
      min_error: 0.001
      fit:
        train_rmse: 0.01235352969
        validation_rmse: 0.01242158321
        mean_abs_error: 0.01705692726
        samples: 259
        outliers: 4
  vc:
    distance:
      degree: 4
      coefficients: [0.02395812567, -0.002626007049, 0.006830329378, -0.06506087783, 0.0209387801, -0.02780893626, 0.02182799722, -0.01149197352, 0.002434976446, -0.00739811577, 0.1820208572, 0.02756214565, -0.04585454966, -0.05424284164, 0.05117019142]
      offset: -0.1027311119
      distance_range_m: [0.4295306042, 4.070909369]
      bearing_range_rad: [-0.4056858472, 0.4084987986]
      min_error: 0.001
      fit:
        train_rmse: 0.02605637718
        validation_rmse: 0.02928897637
        mean_abs_error: 0.02715755506
        samples: 427
        outliers: 67
    bearing:
      degree: 3
      coefficients: [0.01450954321, 0.0470008049, 0.01392472973, -0.02950030951, 0.04784987881, 0.01830531989, -0.1312395778, 0.0382728571, 0.01152398003, -0.0001767797777]
      offset: -0.0002723280269
      distance_range_m: [0.3382553508, 9.243845684]
      bearing_range_rad: [-0.4056858472, 0.4157380569]
      min_error: 0.001
      fit:
        train_rmse: 0.01790401738
        validation_rmse: 0.01843179318
        mean_abs_error: 0.01827837896
        samples: 488
        outliers: 51
  vm:
    distance:
      degree: 1
      coefficients: [0.134077867, 0.06907026515, -0.004384327388]
      offset: -0.1887799613
      distance_range_m: [0.2105915057, 4.38482667]
      bearing_range_rad: [-0.4842332101, 0.4962346372]
      min_error: 0.001
      fit:
        train_rmse: 0.1061740377
        validation_rmse: 0.1071852138
        mean_abs_error: 0.1253506609
        samples: 443
        outliers: 35
    bearing:
      degree: 2
      coefficients: [-0.0003831900705, -0.006993761666, -0.006779403187, 0.03054468025, -0.003403239337, 0.02221074302]
      offset: 0.001233811149
      distance_range_m: [0.2105915057, 5.175643365]
      bearing_range_rad: [-0.5489121123, 0.4962346372]
      min_error: 0.001
      fit:
        train_rmse: 0.01248001106
        validation_rmse: 0.01302291635
        mean_abs_error: 0.01325311931
        samples: 427
        outliers: 51
