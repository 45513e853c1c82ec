#include "Modules/Perception/VisionLearning/VisionMethods.h"

#include <yaml-cpp/yaml.h>

#include "Framework/Error.h"
#include "Framework/Parameters.h"
#include "Modules/Perception/Features/ObstacleGeometry.h"

namespace cuefusion::vision {

std::string toString(Method method) {
  switch (method) {
    case Method::mser_sift:
      return "mser_sift";
    case Method::sift:
      return "sift";
    case Method::fern:
      return "fern";
  }
  return "unknown";
}

SiftRecognizer::SiftRecognizer(features::MserSiftParameters mser,
                               features::DatabaseTrainingParameters training)
    : mser_(true), mser_parameters_(std::move(mser)), training_(training) {}

SiftRecognizer::SiftRecognizer(features::DogSiftParameters dog,
                               features::DatabaseTrainingParameters training)
    : mser_(false), dog_parameters_(dog), training_(training) {}

SiftRecognizer::SiftRecognizer(features::DescriptorDatabase database)
    : database_(std::move(database)) {
  if (database_.kind == "mser_sift") {
    mser_ = true;
    cuefusion::ParameterReader::read(YAML::Load(database_.extractor_yaml), "database",
                                     mser_parameters_);
  } else if (database_.kind == "dog_sift") {
    mser_ = false;
    cuefusion::ParameterReader::read(YAML::Load(database_.extractor_yaml), "database",
                                     dog_parameters_);
  } else {
    throw Error("descriptor database of unknown kind '" + database_.kind + "'");
  }
  detector_ = std::make_unique<features::FeatureObstacleDetector>(makeExtractor(), database_,
                                                                  training_.grouping);
}

std::unique_ptr<features::FeatureExtractor> SiftRecognizer::makeExtractor() const {
  if (mser_) return std::make_unique<features::MserSiftExtractor>(mser_parameters_);
  return std::make_unique<features::DogSiftExtractor>(dog_parameters_);
}

void SiftRecognizer::train(const std::vector<features::LabelledImage>& images) {
  auto extractor = makeExtractor();
  report_ = {};
  database_ = features::trainDescriptorDatabase(*extractor, images, training_, &report_);
  detector_ = std::make_unique<features::FeatureObstacleDetector>(makeExtractor(), database_,
                                                                  training_.grouping);
}

void SiftRecognizer::setRule(const features::MatchRule& rule) {
  database_.rule = rule;
  if (detector_)
    detector_ = std::make_unique<features::FeatureObstacleDetector>(makeExtractor(), database_,
                                                                    training_.grouping);
}

features::FeatureDetection SiftRecognizer::detect(const cv::Mat& image) {
  if (!detector_) return {};
  return detector_->detect(features::toGrey(image));
}

std::vector<ObstacleGroup> SiftRecognizer::groups(const cv::Mat& image, const ImageCamera* camera) {
  std::vector<ObstacleGroup> out;
  if (!detector_) return out;
  const features::FeatureDetection d = detect(image);
  for (const features::FeatureGroup& g : d.groups)
    if (!camera || features::plausibleGroup(g, database_.rule, camera->matrix, camera->info))
      out.push_back({g.box, g.matches()});
  return out;
}

FernRecognizer::FernRecognizer(features::FernParameters parameters) : ferns_(parameters) {}

FernRecognizer::FernRecognizer(features::FernClassifier trained)
    : ferns_(std::move(trained)), threshold_(ferns_.parameters().match_threshold) {}

void FernRecognizer::train(const std::vector<features::LabelledImage>& images) {
  ferns_.train(images);
}

features::FernDetection FernRecognizer::detect(const cv::Mat& image) {
  return ferns_.detect(features::toGrey(image), threshold_);
}

void FernRecognizer::setDecision(double log_odds, int threshold) {
  ferns_.setDecision(log_odds, threshold);
  threshold_ = threshold;
}

std::vector<ObstacleGroup> FernRecognizer::groups(const cv::Mat& image,
                                                  const ImageCamera* /*camera*/) {
  std::vector<ObstacleGroup> out;
  const features::FernDetection d = detect(image);
  for (const features::FeatureGroup& g : d.groups) out.push_back({g.box, g.matches()});
  return out;
}

}  // namespace cuefusion::vision
