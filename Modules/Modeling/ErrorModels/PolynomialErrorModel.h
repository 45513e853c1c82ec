#pragma once
// A 2-D polynomial in (measured distance, measured bearing) that predicts a scheme's expected
// absolute error (paper §4.1). Inputs are clamped to the range the model was fitted on and
// mapped to [-1, 1] there, so that high-degree monomials stay well conditioned and the
// polynomial never extrapolates.

#include <vector>

namespace cuefusion {

/// One training sample: what a scheme measured and how wrong it was.
struct ErrorSample {
  double distance_m = 0.0;   ///< measured distance
  double bearing_rad = 0.0;  ///< measured bearing
  double error = 0.0;        ///< signed error of the modelled quantity (measured - true)
};

/// Expected absolute error as a polynomial of total degree `degree` in (d, θ).
struct PolynomialErrorModel {
  int degree = 0;
  std::vector<double> coefficients{0.05};  ///< monomials ordered by total degree, then θ power
  double offset = 0.0;          ///< mean signed error (bias), subtracted from measurements
  double distance_min_m = 0.0;  ///< valid input range (the fitted data's extent)
  double distance_max_m = 10.0;
  double bearing_min_rad = -3.1416;
  double bearing_max_rad = 3.1416;
  double min_error = 1e-3;  ///< predictions are clamped to at least this
  // Fit quality (informative; not used for prediction).
  double train_rmse = 0.0;       ///< of |error - offset| against the prediction
  double validation_rmse = 0.0;  ///< k-fold cross-validated rmse at the chosen degree
  double mean_abs_error = 0.0;   ///< mean |error - offset| of the training data
  int samples = 0;               ///< fitted on (inliers)
  int outliers = 0;              ///< samples rejected as gross errors (fitErrorModelRobust)
  /// fitErrorModelRobust's inlier set stopped changing within its rounds (not saved).
  bool converged = true;

  /// Expected absolute error at a measured (d, θ); always >= min_error and finite.
  [[nodiscard]] double predict(double distance_m, double bearing_rad) const;
};

/// Number of monomials of total degree <= degree in two variables.
int monomialCount(int degree);

/// Values of every monomial of total degree <= degree at (u, v), in coefficient order.
std::vector<double> monomials(double u, double v, int degree);

/// Options of the least-squares fit and the degree selection.
struct ErrorFitOptions {
  int min_degree = 0;
  int max_degree = 4;
  int folds = 5;                   ///< k-fold cross-validation (sample i is in fold i % folds)
  double ridge = 1e-9;             ///< Tikhonov term on the non-constant coefficients
  double degree_tolerance = 0.02;  ///< pick the lowest degree within this fraction of the best
  double min_error = 1e-3;
};

/// Fits coefficients of a fixed degree by ridge-regularised least squares (Eigen QR).
/// The input range is taken from the samples; `offset` is their mean signed error.
PolynomialErrorModel fitErrorModel(const std::vector<ErrorSample>& samples, int degree,
                                   const ErrorFitOptions& options = {});

/// Chooses the degree in [min_degree, max_degree] by k-fold cross-validation and refits on
/// all samples. Throws std::invalid_argument when there are fewer samples than folds.
PolynomialErrorModel fitErrorModelSelectDegree(const std::vector<ErrorSample>& samples,
                                               const ErrorFitOptions& options = {});

/// fitErrorModelSelectDegree on the inliers: a sample whose |error - offset| exceeds
/// outlier_ratio times the model's prediction is a gross error (a false detection, a
/// detection of another obstacle), not the scheme's measurement noise; the fit is repeated
/// without such samples until the set stops changing (at most max_rounds fits; a set still
/// changing then leaves `converged` false). The model records how many it rejected.
/// outlier_ratio <= 0: no rejection. The set can take dozens of rounds to settle: rendered VC
/// distances swung between 66 and 216 rejected samples for 20 rounds.
PolynomialErrorModel fitErrorModelRobust(const std::vector<ErrorSample>& samples,
                                         double outlier_ratio, int max_rounds = 100,
                                         const ErrorFitOptions& options = {});

}  // namespace cuefusion
