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
      degree: 1
      coefficients: [0.153795753, 0.1270320944, -0.01045601492]
      offset: 0.009147173607
      distance_range_m: [0.3169705534, 2.326494205]
      bearing_range_rad: [-0.5310753973, 0.4830617043]
      min_error: 0.001
      fit:
        train_rmse: 0.1236985385
        validation_rmse: 0.1248952983
        mean_abs_error: 0.1542054787
        samples: 199
        outliers: 30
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
        outliers: 0
  vm:
    distance:
      degree: 1
      coefficients: [0.1885497265, 0.1617129644, -0.02011965494]
      offset: 0.01837694604
      distance_range_m: [0.3436104384, 4.610131299]
      bearing_range_rad: [-0.4672448037, 0.4542581969]
      min_error: 0.001
      fit:
        train_rmse: 0.134291656
        validation_rmse: 0.1358970036
        mean_abs_error: 0.1699481697
        samples: 383
        outliers: 16
    bearing:
      degree: 0
      coefficients: [0.02215679813]
      offset: 7.903917175e-05
      distance_range_m: [0.3436104384, 4.610131299]
      bearing_range_rad: [-0.4672448037, 0.4542581969]
      min_error: 0.001
      fit:
        train_rmse: 0.01634949812
        validation_rmse: 0.01643141007
        mean_abs_error: 0.02215679813
        samples: 398
        outliers: 1
