#include "Modules/Modeling/ErrorModels/PolynomialErrorModel.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cuefusion {
namespace {

/// Maps x in [lo, hi] to [-1, 1] (clamped); a degenerate range maps to 0.
double normalise(double x, double lo, double hi) {
  if (!(hi > lo)) return 0.0;
  const double c = std::clamp(x, lo, hi);
  return 2.0 * (c - lo) / (hi - lo) - 1.0;
}

double rmse(const std::vector<double>& residuals) {
  if (residuals.empty()) return 0.0;
  double sum = 0.0;
  for (double r : residuals) sum += r * r;
  return std::sqrt(sum / static_cast<double>(residuals.size()));
}

}  // namespace

int monomialCount(int degree) { return (degree + 1) * (degree + 2) / 2; }

std::vector<double> monomials(double u, double v, int degree) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(monomialCount(degree)));
  for (int total = 0; total <= degree; ++total)
    for (int j = 0; j <= total; ++j) out.push_back(std::pow(u, total - j) * std::pow(v, j));
  return out;
}

double PolynomialErrorModel::predict(double distance_m, double bearing_rad) const {
  if (!std::isfinite(distance_m)) distance_m = distance_max_m;
  if (!std::isfinite(bearing_rad)) bearing_rad = 0.0;
  const double u = normalise(distance_m, distance_min_m, distance_max_m);
  const double v = normalise(bearing_rad, bearing_min_rad, bearing_max_rad);
  const std::vector<double> m = monomials(u, v, degree);
  double value = 0.0;
  for (std::size_t i = 0; i < m.size() && i < coefficients.size(); ++i)
    value += coefficients[i] * m[i];
  if (!std::isfinite(value)) return std::max(min_error, mean_abs_error);
  return std::max(value, min_error);
}

PolynomialErrorModel fitErrorModel(const std::vector<ErrorSample>& samples, int degree,
                                   const ErrorFitOptions& options) {
  if (degree < 0 || degree > 8) throw std::invalid_argument("error model degree out of range");
  if (samples.empty()) throw std::invalid_argument("no samples to fit an error model");
  PolynomialErrorModel model;
  model.degree = degree;
  model.min_error = options.min_error;
  model.samples = static_cast<int>(samples.size());
  model.distance_min_m = model.bearing_min_rad = std::numeric_limits<double>::infinity();
  model.distance_max_m = model.bearing_max_rad = -std::numeric_limits<double>::infinity();
  double offset = 0.0;
  for (const auto& s : samples) {
    model.distance_min_m = std::min(model.distance_min_m, s.distance_m);
    model.distance_max_m = std::max(model.distance_max_m, s.distance_m);
    model.bearing_min_rad = std::min(model.bearing_min_rad, s.bearing_rad);
    model.bearing_max_rad = std::max(model.bearing_max_rad, s.bearing_rad);
    offset += s.error;
  }
  model.offset = offset / static_cast<double>(samples.size());

  const int n = static_cast<int>(samples.size());
  const int k = monomialCount(degree);
  // Ridge as extra rows sqrt(lambda) * I (constant term unpenalised), solved by QR: better
  // conditioned than the normal equations.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + k - 1, k);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + k - 1);
  for (int i = 0; i < n; ++i) {
    const auto& s = samples[static_cast<std::size_t>(i)];
    const std::vector<double> m =
        monomials(normalise(s.distance_m, model.distance_min_m, model.distance_max_m),
                  normalise(s.bearing_rad, model.bearing_min_rad, model.bearing_max_rad), degree);
    for (int j = 0; j < k; ++j) a(i, j) = m[static_cast<std::size_t>(j)];
    b(i) = std::abs(s.error - model.offset);
  }
  const double lambda = std::sqrt(std::max(options.ridge, 0.0) * static_cast<double>(n));
  for (int j = 1; j < k; ++j) a(n + j - 1, j) = lambda;
  const Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
  model.coefficients.assign(x.data(), x.data() + x.size());

  std::vector<double> residuals;
  double abs_sum = 0.0;
  for (const auto& s : samples) {
    const double target = std::abs(s.error - model.offset);
    abs_sum += target;
    residuals.push_back(model.predict(s.distance_m, s.bearing_rad) - target);
  }
  model.train_rmse = rmse(residuals);
  model.mean_abs_error = abs_sum / static_cast<double>(samples.size());
  return model;
}

PolynomialErrorModel fitErrorModelSelectDegree(const std::vector<ErrorSample>& samples,
                                               const ErrorFitOptions& options) {
  const int folds = std::max(2, options.folds);
  if (static_cast<int>(samples.size()) < folds)
    throw std::invalid_argument("need at least " + std::to_string(folds) +
                                " samples to choose an error model's degree, got " +
                                std::to_string(samples.size()));
  std::vector<double> cv(static_cast<std::size_t>(options.max_degree + 1),
                         std::numeric_limits<double>::infinity());
  for (int degree = options.min_degree; degree <= options.max_degree; ++degree) {
    std::vector<double> residuals;
    for (int fold = 0; fold < folds; ++fold) {
      std::vector<ErrorSample> train;
      std::vector<ErrorSample> held_out;
      for (std::size_t i = 0; i < samples.size(); ++i)
        (static_cast<int>(i % static_cast<std::size_t>(folds)) == fold ? held_out : train)
            .push_back(samples[i]);
      // Too few training samples for this many coefficients: the degree is not identifiable.
      if (static_cast<int>(train.size()) < monomialCount(degree)) {
        residuals.clear();
        break;
      }
      const PolynomialErrorModel m = fitErrorModel(train, degree, options);
      for (const auto& s : held_out)
        residuals.push_back(m.predict(s.distance_m, s.bearing_rad) - std::abs(s.error - m.offset));
    }
    if (!residuals.empty()) cv[static_cast<std::size_t>(degree)] = rmse(residuals);
  }
  double best = std::numeric_limits<double>::infinity();
  for (double e : cv) best = std::min(best, e);
  int chosen = options.min_degree;
  for (int degree = options.min_degree; degree <= options.max_degree; ++degree) {
    if (cv[static_cast<std::size_t>(degree)] <= best * (1.0 + options.degree_tolerance) + 1e-12) {
      chosen = degree;
      break;
    }
  }
  PolynomialErrorModel model = fitErrorModel(samples, chosen, options);
  model.validation_rmse = cv[static_cast<std::size_t>(chosen)];
  return model;
}

PolynomialErrorModel fitErrorModelRobust(const std::vector<ErrorSample>& samples,
                                         double outlier_ratio, int max_rounds,
                                         const ErrorFitOptions& options) {
  PolynomialErrorModel model = fitErrorModelSelectDegree(samples, options);
  if (!(outlier_ratio > 0.0)) return model;
  const int folds = std::max(2, options.folds);
  std::vector<bool> inlier(samples.size(), true);
  bool converged = false;
  for (int round = 1; round < max_rounds; ++round) {
    std::vector<ErrorSample> kept;
    std::vector<bool> next(samples.size());
    bool changed = false;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto& s = samples[i];
      next[i] = std::abs(s.error - model.offset) <=
                outlier_ratio * model.predict(s.distance_m, s.bearing_rad);
      changed = changed || next[i] != inlier[i];
      if (next[i]) kept.push_back(s);
    }
    if (!changed) {
      converged = true;
      break;
    }
    // Too few inliers to choose a degree: the samples are not one noise process; keep the fit.
    if (static_cast<int>(kept.size()) < folds) break;
    inlier = next;
    model = fitErrorModelSelectDegree(kept, options);
    model.outliers = static_cast<int>(samples.size() - kept.size());
  }
  model.converged = converged;
  return model;
}

}  // namespace cuefusion
