// The error-model fit recovers known polynomials, picks their degree, and its file reads back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "Framework/Error.h"
#include "Modules/Modeling/ErrorModels/PolynomialErrorModel.h"
#include "Modules/Modeling/ErrorModels/SchemeErrorModels.h"

namespace cuefusion {
namespace {

/// A known error surface of total degree 2 over d in [0.5, 4], theta in [-0.4, 0.4].
double knownError(double d, double theta) {
  return 0.02 + 0.03 * d + 0.01 * d * d + 0.2 * theta * theta;
}

/// Samples on a grid, each twice with opposite signs so the mean signed error is exactly 0.
std::vector<ErrorSample> gridSamples(double noise_std, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_std);
  std::vector<ErrorSample> samples;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 9; ++j) {
      const double d = 0.5 + 3.5 * i / 14.0;
      const double theta = -0.4 + 0.8 * j / 8.0;
      const double e = knownError(d, theta) + (noise_std > 0.0 ? noise(rng) : 0.0);
      samples.push_back({d, theta, e});
      samples.push_back({d, theta, -e});
    }
  return samples;
}

TEST(ErrorModelFit, RecoversNoiseFreePolynomialAndPicksItsDegree) {
  const auto model = fitErrorModelSelectDegree(gridSamples(0.0, 1));
  EXPECT_EQ(model.degree, 2);
  EXPECT_NEAR(model.offset, 0.0, 1e-12);
  for (double d : {0.6, 1.7, 3.9})
    for (double theta : {-0.35, 0.0, 0.2})
      EXPECT_NEAR(model.predict(d, theta), knownError(d, theta), 1e-4);
  // Held-out grid edges are clamped to the training folds' range, hence not exactly zero.
  EXPECT_LT(model.validation_rmse, 2e-3);
  EXPECT_LT(model.train_rmse, 1e-6);
}

TEST(ErrorModelFit, NoisyPolynomialStillPicksDegreeTwoAndPredictsClosely) {
  const auto model = fitErrorModelSelectDegree(gridSamples(0.005, 7));
  EXPECT_EQ(model.degree, 2);
  for (double d : {0.6, 1.7, 3.9})
    for (double theta : {-0.35, 0.0, 0.2})
      EXPECT_NEAR(model.predict(d, theta), knownError(d, theta), 0.004);
}

TEST(ErrorModelFit, RobustFitIgnoresGrossErrorsAndCountsThem) {
  // The noisy polynomial plus one false detection per ten samples, 2-3 m off (one sign, as
  // detections of a farther robot are; over 6 times the largest expected error): the plain
  // fit is pulled up and biased, the robust one recovers the polynomial and rejects them.
  const auto clean_samples = gridSamples(0.005, 7);
  auto samples = clean_samples;
  int gross = 0;
  for (std::size_t i = 0; i < clean_samples.size(); i += 10, ++gross)
    samples.push_back({clean_samples[i].distance_m, clean_samples[i].bearing_rad,
                       -2.0 - 0.1 * static_cast<double>(i % 11)});
  const auto plain = fitErrorModelSelectDegree(samples);
  const auto robust = fitErrorModelRobust(samples, 4.0);
  EXPECT_EQ(plain.outliers, 0);
  EXPECT_GT(plain.predict(1.7, 0.0), 2.0 * knownError(1.7, 0.0));
  EXPECT_EQ(robust.outliers, gross);
  EXPECT_EQ(robust.samples, static_cast<int>(samples.size()) - gross);
  EXPECT_NEAR(robust.offset, 0.0, 0.005);
  for (double d : {0.6, 1.7, 3.9})
    for (double theta : {-0.35, 0.0, 0.2})
      EXPECT_NEAR(robust.predict(d, theta), knownError(d, theta), 0.01);
  // Without gross errors nothing is rejected: the fit is the plain one.
  const auto clean = fitErrorModelRobust(clean_samples, 4.0);
  EXPECT_EQ(clean.outliers, 0);
  EXPECT_EQ(clean.degree, 2);
}

TEST(ErrorModelFit, RobustFitSaysWhetherItsInlierSetSettled) {
  // The gross errors of RobustFitIgnoresGrossErrorsAndCountsThem take one refit to reject and
  // one more to see that nothing changes: two fits are not enough to know it settled.
  const auto clean = gridSamples(0.005, 7);
  auto samples = clean;
  for (std::size_t i = 0; i < clean.size(); i += 10)
    samples.push_back(
        {clean[i].distance_m, clean[i].bearing_rad, -2.0 - 0.1 * static_cast<double>(i % 11)});
  EXPECT_FALSE(fitErrorModelRobust(samples, 4.0, 2).converged);
  const auto settled = fitErrorModelRobust(samples, 4.0);
  EXPECT_TRUE(settled.converged);
  EXPECT_EQ(settled.outliers, 27);
}

TEST(ErrorModelFit, ConstantErrorGivesDegreeZero) {
  std::vector<ErrorSample> samples;
  samples.reserve(40);
  for (int i = 0; i < 40; ++i)
    samples.push_back({0.5 + 0.1 * i, 0.01 * (i % 7), (i % 2 ? 1 : -1) * 0.07});
  const auto model = fitErrorModelSelectDegree(samples);
  EXPECT_EQ(model.degree, 0);
  EXPECT_NEAR(model.predict(1.0, 0.0), 0.07, 1e-9);
}

TEST(ErrorModelFit, CubicInDistanceNeedsDegreeThree) {
  std::vector<ErrorSample> samples;
  for (int i = 0; i < 60; ++i) {
    const double d = 0.3 + 0.06 * i;
    const double e = 0.05 + 0.02 * (d - 2.0) * (d - 2.0) * (d - 2.0) + 0.2;
    samples.push_back({d, 0.0, e});
    samples.push_back({d, 0.0, -e});
  }
  EXPECT_EQ(fitErrorModelSelectDegree(samples).degree, 3);
}

TEST(ErrorModelFit, PredictionIsClampedToPositiveMinimumAndFittedRange) {
  PolynomialErrorModel m;
  m.degree = 1;
  m.coefficients = {0.0, 1.0, 0.0};  // u (normalised distance)
  m.distance_min_m = 1.0;
  m.distance_max_m = 3.0;
  m.min_error = 0.01;
  EXPECT_DOUBLE_EQ(m.predict(1.0, 0.0), 0.01);  // u = -1 -> clamped to the minimum
  EXPECT_DOUBLE_EQ(m.predict(3.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(m.predict(30.0, 0.0), 1.0);  // never extrapolates beyond the range
  EXPECT_GE(m.predict(std::nan(""), 0.0), 0.01);
}

TEST(ErrorModelFit, LearnsTheBiasAsOffset) {
  std::vector<ErrorSample> samples;
  samples.reserve(50);
  for (int i = 0; i < 50; ++i)
    samples.push_back({1.0 + 0.05 * i, 0.0, 0.1 + (i % 2 ? 0.03 : -0.03)});
  const auto m = fitErrorModelSelectDegree(samples);
  EXPECT_NEAR(m.offset, 0.1, 1e-9);
  EXPECT_NEAR(m.predict(2.0, 0.0), 0.03, 1e-6);
}

TEST(ErrorModelFit, TooFewSamplesIsAnError) {
  EXPECT_THROW(fitErrorModelSelectDegree({{1.0, 0.0, 0.1}}), std::invalid_argument);
}

class ErrorModelFile : public ::testing::Test {
 protected:
  std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("cuefusion_error_models_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
  void TearDown() override { std::filesystem::remove(path); }
  void write(const std::string& text) { std::ofstream(path) << text; }
};

TEST_F(ErrorModelFile, RoundTripsExactly) {
  SchemeErrorModels models = SchemeErrorModels::paperDefaults();
  models[Scheme::vm].distance = fitErrorModelSelectDegree(gridSamples(0.005, 3));
  saveErrorModels(path.string(), models);
  const SchemeErrorModels back = loadErrorModels(path.string());
  EXPECT_EQ(back[Scheme::vm].distance.degree, models[Scheme::vm].distance.degree);
  for (double d : {0.7, 2.0, 3.5})
    EXPECT_NEAR(back[Scheme::vm].distance.predict(d, 0.1),
                models[Scheme::vm].distance.predict(d, 0.1), 1e-9);
  EXPECT_FALSE(back[Scheme::us].bearing.has_value());
  ASSERT_TRUE(back[Scheme::vc].bearing.has_value());
  EXPECT_EQ(errorModelsYaml(back), errorModelsYaml(models));
}

TEST_F(ErrorModelFile, WrongCoefficientCountNamesFileLineAndKey) {
  SchemeErrorModels models = SchemeErrorModels::paperDefaults();
  std::string text = errorModelsYaml(models);
  // Give the first model (us.distance) degree 1 but keep its single coefficient.
  const auto at = text.find("degree: 0");
  text.replace(at, 9, "degree: 1");
  write(text);
  try {
    loadErrorModels(path.string());
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.key(), "schemes.us.distance.coefficients");
    EXPECT_GT(e.line(), 0);
  }
}

TEST_F(ErrorModelFile, DegreeOutOfRangeAndMissingKeyAreErrors) {
  std::string text = errorModelsYaml(SchemeErrorModels::paperDefaults());
  std::string bad_degree = text;
  bad_degree.replace(bad_degree.find("degree: 0"), 9, "degree: 7");
  write(bad_degree);
  EXPECT_THROW(loadErrorModels(path.string()), ConfigError);
  std::string missing = text;
  const auto key_at = missing.find("min_error:");
  const auto line_start = missing.rfind('\n', key_at) + 1;
  missing.erase(line_start, missing.find('\n', key_at) - line_start + 1);
  write(missing);
  try {
    loadErrorModels(path.string());
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "schemes.us.distance.min_error");
  }
}

TEST_F(ErrorModelFile, MissingFileIsAnError) {
  EXPECT_THROW(loadErrorModels((path.string() + ".absent")), ConfigError);
}

}  // namespace
}  // namespace cuefusion
