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
      coefficients: [0.02954722475, -0.004029930619, 0.01815114421, -0.07245395194, 0.01391408821, -0.06636756067, 0.02197291654, -0.01214093019, 0.008257648118, -0.02648767923, 0.1832282923, 0.04567509459, -0.0535840216, -0.08556237848, 0.1183873796]
      offset: -0.0994276366
      distance_range_m: [0.4295306042, 4.070909369]
      bearing_range_rad: [-0.4436044822, 0.4623495432]
      min_error: 0.001
      fit:
        train_rmse: 0.02804238228
        validation_rmse: 0.03067738455
        mean_abs_error: 0.02931849031
        samples: 435
        outliers: 60
    bearing:
      degree: 3
      coefficients: [0.01843675052, 0.05346086827, 0.02860145976, -0.04998609345, 0.08476699881, 0.008659736936, -0.1494080698, 0.08135543991, 0.001217574987, -0.02664096409]
      offset: -0.001644650913
      distance_range_m: [0.3382553508, 9.243845684]
      bearing_range_rad: [-0.4755181191, 0.4825842488]
      min_error: 0.001
      fit:
        train_rmse: 0.01966261547
        validation_rmse: 0.02016428657
        mean_abs_error: 0.01714180062
        samples: 431
        outliers: 120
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
