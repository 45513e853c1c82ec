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
      degree: 0
      coefficients: [0.3170185864]
      offset: -0.1411453473
      distance_range_m: [0.296952982, 2.326494205]
      bearing_range_rad: [-0.5310753973, 0.4830617043]
      min_error: 0.001
      fit:
        train_rmse: 0.4121968812
        validation_rmse: 0.4160307491
        mean_abs_error: 0.3170185864
        samples: 229
    bearing:
      degree: 0
      coefficients: [0.03742565141]
      offset: -0.0007738440627
      distance_range_m: [0.296952982, 2.326494205]
      bearing_range_rad: [-0.5310753973, 0.4830617043]
      min_error: 0.001
      fit:
        train_rmse: 0.03084257054
        validation_rmse: 0.03101545053
        mean_abs_error: 0.03742565141
        samples: 229
  vm:
    distance:
      degree: 1
      coefficients: [0.2320396418, 0.1658304379, -0.02831697487]
      offset: 0.02403694768
      distance_range_m: [0.3436104384, 4.610131299]
      bearing_range_rad: [-0.4672448037, 0.4542581969]
      min_error: 0.001
      fit:
        train_rmse: 0.2743759228
        validation_rmse: 0.2770649462
        mean_abs_error: 0.2119813788
        samples: 399
    bearing:
      degree: 0
      coefficients: [0.02235355211]
      offset: 0.0003230393797
      distance_range_m: [0.3436104384, 4.610131299]
      bearing_range_rad: [-0.4672448037, 0.4542581969]
      min_error: 0.001
      fit:
        train_rmse: 0.0167434627
        validation_rmse: 0.0167909868
        mean_abs_error: 0.02235355211
        samples: 399
