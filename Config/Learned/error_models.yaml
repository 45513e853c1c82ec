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
      coefficients: [0.02706319016, -0.004225716641, 0.01182817864, -0.06862841623, 0.01718386843, -0.02773712371, 0.0226800662, -0.007592361487, 0.00404030033, -0.01205156554, 0.1789923893, 0.01410131799, -0.03569232809, -0.03891717448, 0.04477235833]
      offset: -0.1009403227
      distance_range_m: [0.4295306042, 4.070909369]
      bearing_range_rad: [-0.3873704693, 0.393851446]
      min_error: 0.001
      fit:
        train_rmse: 0.02733995619
        validation_rmse: 0.02984956732
        mean_abs_error: 0.02863860516
        samples: 440
        outliers: 54
    bearing:
      degree: 4
      coefficients: [-0.008734462521, -0.1139483947, -0.03951192982, -0.1213565012, -0.1679672503, -0.07394708564, 0.2954274734, -0.2318651758, -0.007935632115, 0.02041693422, 0.3992069719, -0.1158016384, 0.05771377169, 0.03853942897, 0.08187346363]
      offset: -0.001428815129
      distance_range_m: [0.3382553508, 9.243845684]
      bearing_range_rad: [-0.3892031932, 0.3945834765]
      min_error: 0.001
      fit:
        train_rmse: 0.01979094254
        validation_rmse: 0.02058596484
        mean_abs_error: 0.01893964661
        samples: 438
        outliers: 101
  vm:
    distance:
      degree: 1
      coefficients: [0.1337420529, 0.0700550464, -0.00368855284]
      offset: -0.1902645075
      distance_range_m: [0.205524346, 4.384669838]
      bearing_range_rad: [-0.414097172, 0.4596355621]
      min_error: 0.001
      fit:
        train_rmse: 0.1059119881
        validation_rmse: 0.1067809036
        mean_abs_error: 0.1250126433
        samples: 445
        outliers: 33
    bearing:
      degree: 2
      coefficients: [0.001840715528, -0.002628017451, 0.002191771177, 0.02120470219, 0.001222988011, 0.003312394981]
      offset: -0.0016522886
      distance_range_m: [0.205524346, 5.173978667]
      bearing_range_rad: [-0.414097172, 0.4596355621]
      min_error: 0.001
      fit:
        train_rmse: 0.007454076295
        validation_rmse: 0.007579300389
        mean_abs_error: 0.007692121426
        samples: 436
        outliers: 42
