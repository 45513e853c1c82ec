#pragma once
// The three recognisers the paper compares (MSER-SIFT, DoG-SIFT, FERN) behind one interface:
// train on labelled images, find obstacle groups (box + obstacle matches) in a test image.
// Built on the features library (Modules/Perception/Features/).

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "Modules/Perception/Features/DatabaseTraining.h"
#include "Modules/Perception/Features/DogSiftExtractor.h"
#include "Modules/Perception/Features/FeatureObstacleDetector.h"
#include "Modules/Perception/Features/FernClassifier.h"
#include "Modules/Perception/Features/MserSiftExtractor.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"

namespace cuefusion::vision {

/// Where the camera of an image was (the robot knows it from its joints; rendered sets from
/// the view): lets a recogniser check that a detection stands on the ground.
struct ImageCamera {
  CameraMatrix matrix;
  CameraInfo info;
};

/// One group of obstacle-labelled features in an image.
struct ObstacleGroup {
  cv::Rect2d box;
  int matches = 0;
};

/// The paper's methods.
enum class Method { mser_sift, sift, fern };
/// "mser_sift", "sift", "fern".
std::string toString(Method method);

/// A trainable recogniser.
class Recognizer {
 public:
  virtual ~Recognizer() = default;
  /// Replaces any previous training.
  virtual void train(const std::vector<features::LabelledImage>& images) = 0;
  /// Obstacle groups of an image (BGR or grey), largest first. With the image's camera, groups
  /// the learned decision finds geometrically implausible are left out (SIFT recognisers with
  /// MatchRule::max_distance_disagreement); camera may be null (not known).
  virtual std::vector<ObstacleGroup> groups(const cv::Mat& image, const ImageCamera* camera) = 0;
  /// The learned threshold (obstacle matches that make a group an obstacle).
  virtual void setThreshold(int threshold) = 0;
  /// Writes the learned model to a file (throws cuefusion::Error on failure).
  virtual void save(const std::string& file) const = 0;
};

/// MSER-SIFT or DoG-SIFT: an extractor, a descriptor database and the shared classifier.
class SiftRecognizer : public Recognizer {
 public:
  /// mser_sift with these extractor parameters.
  SiftRecognizer(features::MserSiftParameters mser, features::DatabaseTrainingParameters training);
  /// sift (OpenCV's full DoG + SIFT).
  SiftRecognizer(features::DogSiftParameters dog, features::DatabaseTrainingParameters training);
  /// A previously saved database (kind and extractor parameters from the file).
  explicit SiftRecognizer(features::DescriptorDatabase database);
  void train(const std::vector<features::LabelledImage>& images) override;
  std::vector<ObstacleGroup> groups(const cv::Mat& image, const ImageCamera* camera) override;
  /// The full classification of an image (features, labels, groups); empty untrained.
  features::FeatureDetection detect(const cv::Mat& image);
  void setThreshold(int threshold) override { database_.match_threshold = threshold; }
  /// The match rule (obstacle/background distance ratio, absolute limit) used from now on.
  void setRule(const features::MatchRule& rule);
  void save(const std::string& file) const override { database_.save(file); }
  [[nodiscard]] const features::GroupingParameters& grouping() const { return training_.grouping; }
  [[nodiscard]] const features::DescriptorDatabase& database() const { return database_; }
  [[nodiscard]] const features::DatabaseTrainingReport& report() const { return report_; }

 private:
  std::unique_ptr<features::FeatureExtractor> makeExtractor() const;
  bool mser_ = true;
  features::MserSiftParameters mser_parameters_;
  features::DogSiftParameters dog_parameters_;
  features::DatabaseTrainingParameters training_;
  features::DescriptorDatabase database_;
  features::DatabaseTrainingReport report_;
  std::unique_ptr<features::FeatureObstacleDetector> detector_;
};

/// Random ferns.
class FernRecognizer : public Recognizer {
 public:
  explicit FernRecognizer(features::FernParameters parameters = {});
  explicit FernRecognizer(features::FernClassifier trained);
  /// The full classification of an image (keypoints, log-odds, labels, groups).
  features::FernDetection detect(const cv::Mat& image);
  /// The log-odds above which a keypoint is obstacle (stored in the model) and the threshold.
  void setDecision(double log_odds, int threshold);
  void train(const std::vector<features::LabelledImage>& images) override;
  /// FERN keypoints carry no votes: the camera is not used.
  std::vector<ObstacleGroup> groups(const cv::Mat& image, const ImageCamera* camera) override;
  void setThreshold(int threshold) override { threshold_ = threshold; }
  /// Saves the model; its stored threshold is the one it was trained with (see vision.md).
  void save(const std::string& file) const override { ferns_.save(file); }
  [[nodiscard]] const features::FernClassifier& classifier() const { return ferns_; }
  [[nodiscard]] int threshold() const { return threshold_; }

 private:
  features::FernClassifier ferns_;
  int threshold_ = 0;
};

}  // namespace cuefusion::vision
