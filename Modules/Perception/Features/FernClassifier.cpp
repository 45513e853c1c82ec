#include "Modules/Perception/Features/FernClassifier.h"

#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "Framework/Error.h"
#include "Framework/Parameters.h"
#include "Modules/Perception/Features/BinaryIo.h"
#include "Modules/Perception/Features/FeatureObstacleDetector.h"
#include "Modules/Perception/Features/ScaleSpace.h"

namespace cuefusion::features {

namespace {
constexpr char kMagic[] = "CFFERNS1";
constexpr std::uint32_t kVersion = 1;
constexpr int kClasses = 2;

/// Uniform double in [lo, hi) from the top 53 bits (portable, unlike std distributions).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

float pixel(const cv::Mat& image, int x, int y) {
  x = std::clamp(x, 0, image.cols - 1);
  y = std::clamp(y, 0, image.rows - 1);
  return image.ptr<float>(y)[x];
}
}  // namespace

FernClassifier::FernClassifier(FernParameters parameters) : params_(parameters) {
  if (params_.ferns < 1 || params_.ferns > 1000)
    throw Error("ferns must be 1..1000, got " + std::to_string(params_.ferns));
  if (params_.depth < 1 || params_.depth > 16)
    throw Error("depth must be 1..16, got " + std::to_string(params_.depth));
  if (params_.patch_size_px < 4) throw Error("patch_size_px must be >= 4");
  if (!(params_.min_scale > 0.0) || params_.max_scale < params_.min_scale)
    throw Error("need 0 < min_scale <= max_scale");
  if (!(params_.dirichlet_prior > 0.0)) throw Error("dirichlet_prior must be positive");
  drawTests();
}

void FernClassifier::drawTests() {
  std::mt19937_64 rng(params_.seed);
  const double half = 0.5 * params_.patch_size_px;
  tests_.resize(static_cast<std::size_t>(params_.ferns) * params_.depth * 4);
  for (float& value : tests_) value = static_cast<float>(uniform(rng, -half, half));
}

void FernClassifier::prepare(const cv::Mat& grey, std::vector<cv::KeyPoint>& keypoints) {
  keypoints.clear();
  cv::FAST(grey, keypoints, params_.fast_threshold, true);
  cv::KeyPointsFilter::retainBest(keypoints, params_.max_keypoints);
  // retainBest keeps ties in input order but may reorder: fix a deterministic order.
  std::stable_sort(keypoints.begin(), keypoints.end(),
                   [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
                     return a.pt.y != b.pt.y ? a.pt.y < b.pt.y : a.pt.x < b.pt.x;
                   });
  for (cv::KeyPoint& keypoint : keypoints)
    keypoint.size = 0.5f * static_cast<float>(params_.patch_size_px);
  grey.convertTo(smoothed_, CV_32F);
  cv::GaussianBlur(smoothed_, smoothed_, cv::Size(), params_.smoothing_sigma_px,
                   params_.smoothing_sigma_px, cv::BORDER_REPLICATE);
}

float FernClassifier::logOdds(const cv::KeyPoint& keypoint) const {
  const int x = static_cast<int>(std::lround(keypoint.pt.x));
  const int y = static_cast<int>(std::lround(keypoint.pt.y));
  const int leaves = 1 << params_.depth;
  float sum = 0.f;
  const float* test = tests_.data();
  for (int f = 0; f < params_.ferns; ++f) {
    int leaf = 0;
    for (int d = 0; d < params_.depth; ++d, test += 4) {
      const float a =
          pixel(smoothed_, x + static_cast<int>(test[0]), y + static_cast<int>(test[1]));
      const float b =
          pixel(smoothed_, x + static_cast<int>(test[2]), y + static_cast<int>(test[3]));
      leaf = (leaf << 1) | (a < b ? 1 : 0);
    }
    const float* p = &log_probability_[(static_cast<std::size_t>(f) * leaves + leaf) * kClasses];
    sum += p[1] - p[0];
  }
  return sum;
}

void FernClassifier::train(const std::vector<LabelledImage>& images,
                           DatabaseTrainingReport* report) {
  const int leaves = 1 << params_.depth;
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(params_.ferns) * leaves * kClasses, 0);
  std::array<double, kClasses> totals{};
  std::mt19937_64 rng(params_.seed ^ 0x9e3779b97f4a7c15ull);
  DatabaseTrainingReport local;
  std::vector<BoxPair> pairs;
  std::vector<cv::KeyPoint> keypoints;
  const int tests = params_.ferns * params_.depth;
  for (const LabelledImage& labelled : images) {
    const cv::Mat grey = toGrey(labelled.image);
    if (grey.empty()) continue;
    ++local.images;
    prepare(grey, keypoints);
    collectBoxPairs(keypoints, labelled.obstacles, params_.grouping, 3, pairs);
    for (const cv::KeyPoint& keypoint : keypoints) {
      bool in_box = false, near_box = false;
      for (const cv::Rect& box : labelled.obstacles) {
        const cv::Rect near(box.x - params_.background_margin_px,
                            box.y - params_.background_margin_px,
                            box.width + 2 * params_.background_margin_px,
                            box.height + 2 * params_.background_margin_px);
        in_box = in_box || box.contains(cv::Point(static_cast<int>(keypoint.pt.x),
                                                  static_cast<int>(keypoint.pt.y)));
        near_box = near_box || near.contains(cv::Point(static_cast<int>(keypoint.pt.x),
                                                       static_cast<int>(keypoint.pt.y)));
      }
      if (!in_box && near_box) continue;
      const int label = in_box ? 1 : 0;
      (in_box ? local.obstacle_features : local.background_features) += 1;
      for (int view = 0; view <= params_.training_views; ++view) {
        // View 0 is the patch itself; the others are random affine warps of it.
        double m00 = 1, m01 = 0, m10 = 0, m11 = 1;
        if (view > 0) {
          const double angle = uniform(rng, -params_.max_rotation_rad, params_.max_rotation_rad);
          const double scale =
              std::exp(uniform(rng, std::log(params_.min_scale), std::log(params_.max_scale)));
          const double shear = uniform(rng, -params_.max_shear, params_.max_shear);
          const double c = std::cos(angle) * scale, s = std::sin(angle) * scale;
          m00 = c;
          m01 = c * shear - s;
          m10 = s;
          m11 = s * shear + c;
        }
        const float* test = tests_.data();
        for (int f = 0; f < params_.ferns; ++f) {
          int leaf = 0;
          for (int d = 0; d < params_.depth; ++d, test += 4) {
            const float ax = keypoint.pt.x + static_cast<float>(m00 * test[0] + m01 * test[1]);
            const float ay = keypoint.pt.y + static_cast<float>(m10 * test[0] + m11 * test[1]);
            const float bx = keypoint.pt.x + static_cast<float>(m00 * test[2] + m01 * test[3]);
            const float by = keypoint.pt.y + static_cast<float>(m10 * test[2] + m11 * test[3]);
            leaf = (leaf << 1) |
                   (sampleBilinear(smoothed_, ax, ay) < sampleBilinear(smoothed_, bx, by) ? 1 : 0);
          }
          ++counts[(static_cast<std::size_t>(f) * leaves + leaf) * kClasses + label];
        }
        totals[label] += 1.0;
      }
    }
    (void)tests;
  }
  log_probability_.resize(counts.size());
  const double prior = params_.dirichlet_prior;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const int label = static_cast<int>(i % kClasses);
    log_probability_[i] =
        static_cast<float>(std::log((counts[i] + prior) / (totals[label] + prior * leaves)));
  }
  calibration_ = learnBoxCalibration(pairs);
  if (report) *report = local;
}

FernDetection FernClassifier::detect(const cv::Mat& grey, int threshold_override) {
  FernDetection detection;
  detection.threshold = threshold_override > 0 ? threshold_override : params_.match_threshold;
  if (grey.empty() || grey.type() != CV_8UC1) return detection;
  prepare(grey, detection.keypoints);
  detection.labels.assign(detection.keypoints.size(), FeatureLabel::background);
  detection.log_odds.assign(detection.keypoints.size(), 0.f);
  if (empty()) return detection;
  for (std::size_t i = 0; i < detection.keypoints.size(); ++i) {
    detection.log_odds[i] = logOdds(detection.keypoints[i]);
    if (detection.log_odds[i] > params_.decision_log_odds)
      detection.labels[i] = FeatureLabel::obstacle;
  }
  detection.groups = groupObstacleFeatures(detection.keypoints, detection.labels, params_.grouping);
  return detection;
}

void FernClassifier::setDecision(double decision_log_odds, int match_threshold) {
  params_.decision_log_odds = decision_log_odds;
  params_.match_threshold = std::max(1, match_threshold);
}

void FernClassifier::save(const std::filesystem::path& file) const {
  ByteWriter out;
  out.putBytes(reinterpret_cast<const std::uint8_t*>(kMagic), sizeof(kMagic) - 1);
  out.put(kVersion);
  FernParameters copy = params_;
  out.putString(ParameterWriter::toYaml(copy));
  out.put(calibration_.height_ratio);
  out.put(calibration_.width_ratio);
  out.put(calibration_.center_x_offset);
  out.put(calibration_.bottom_offset);
  out.put(static_cast<std::int32_t>(calibration_.samples));
  out.put(static_cast<std::uint32_t>(log_probability_.size()));
  out.putBytes(reinterpret_cast<const std::uint8_t*>(log_probability_.data()),
               log_probability_.size() * sizeof(float));
  out.writeWithChecksum(file.string());
}

FernClassifier FernClassifier::load(const std::filesystem::path& file) {
  ByteReader in(file.string(), std::string(kMagic, sizeof(kMagic) - 1));
  const auto version = in.get<std::uint32_t>("version");
  if (version != kVersion)
    throw in.error("version " + std::to_string(version) + ", expected " + std::to_string(kVersion));
  FernParameters parameters;
  const std::string yaml = in.getString("parameters");
  try {
    ParameterReader::read(YAML::Load(yaml), file.string() + " (embedded parameters)", parameters);
  } catch (const YAML::Exception& e) {
    throw in.error(std::string("embedded parameters: ") + e.what());
  }
  FernClassifier classifier(parameters);  // redraws the same tests from the stored seed
  classifier.calibration_.height_ratio = in.get<double>("calibration");
  classifier.calibration_.width_ratio = in.get<double>("calibration");
  classifier.calibration_.center_x_offset = in.get<double>("calibration");
  classifier.calibration_.bottom_offset = in.get<double>("calibration");
  classifier.calibration_.samples = in.get<std::int32_t>("calibration");
  const auto size = in.get<std::uint32_t>("table size");
  const std::size_t expected =
      static_cast<std::size_t>(parameters.ferns) * (1u << parameters.depth) * kClasses;
  if (size != expected)
    throw in.error("table size " + std::to_string(size) + ", expected " + std::to_string(expected));
  const std::uint8_t* data = in.getBytes(size * sizeof(float), "tables");
  in.expectEnd();
  classifier.log_probability_.resize(size);
  std::memcpy(classifier.log_probability_.data(), data, size * sizeof(float));
  for (const float value : classifier.log_probability_)
    if (!std::isfinite(value)) throw in.error("non-finite probability in the tables");
  return classifier;
}

}  // namespace cuefusion::features
