# Learned by `cuefusion learn error-models`: expected absolute error of each scheme's
# distance (m) and bearing (rad) as a polynomial in the measured (d, bearing).
provenance:
  command: cuefusion learn error-models
  config_scenario: fusion-oracle
  percepts: "ORACLE FALLBACK: scenario 'fusion-oracle' takes VC and VM from PerceptOracle"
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
      degree: 2
      coefficients: [0.1879763544, 0.3173015955, -0.03880273819, 0.2333401536, -0.02545663106, 0.02581293199]
      offset: 0.002805779214
      distance_range_m: [0.334984443, 3.197754519]
      bearing_range_rad: [-0.4706489699, 0.4568060905]
      min_error: 0.001
      fit:
        train_rmse: 0.1423615708
        validation_rmse: 0.150183282
        mean_abs_error: 0.1729496914
        samples: 192
        outliers: 21
    bearing:
      degree: 0
      coefficients: [0.0377436064]
      offset: 0.0009345956438
      distance_range_m: [0.334984443, 3.197754519]
      bearing_range_rad: [-0.4706489699, 0.4568060905]
      min_error: 0.001
      fit:
        train_rmse: 0.02999920575
        validation_rmse: 0.0305742804
        mean_abs_error: 0.0377436064
        samples: 213
        outliers: 0
  vm:
    distance:
      degree: 1
      coefficients: [0.1897358781, 0.1611661881, 0.02415788017]
      offset: 0.01277923396
      distance_range_m: [0.4308077938, 4.568286943]
      bearing_range_rad: [-0.4840178969, 0.4567163866]
      min_error: 0.001
      fit:
        train_rmse: 0.1249422705
        validation_rmse: 0.126270484
        mean_abs_error: 0.1680863296
        samples: 406
        outliers: 14
    bearing:
      degree: 0
      coefficients: [0.02337575886]
      offset: -0.001735322383
      distance_range_m: [0.4308077938, 4.568286943]
      bearing_range_rad: [-0.4840178969, 0.4567163866]
      min_error: 0.001
      fit:
        train_rmse: 0.0171596535
        validation_rmse: 0.01720906017
        mean_abs_error: 0.02337575886
        samples: 418
        outliers: 2
