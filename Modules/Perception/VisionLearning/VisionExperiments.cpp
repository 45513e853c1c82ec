#include "Modules/Perception/VisionLearning/VisionExperiments.h"

#include <yaml-cpp/yaml.h>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "Framework/Error.h"
#include "Framework/Parameters.h"

namespace cuefusion::vision {
namespace {

std::uint64_t learnedSeed(const std::filesystem::path& learned_dir) {
  const auto file = learned_dir / "vision_tuning.yaml";
  if (!std::filesystem::exists(file)) return 1;
  const YAML::Node node = YAML::LoadFile(file.string());
  return node["seed"] ? node["seed"].as<std::uint64_t>() : 1;
}

std::function<void(int, int)> progressOf(const ExperimentRun& run, const std::string& what) {
  return [&run, what](int done, int total) {
    if (done == total || done % 50 == 0)
      run.log(what + ": " + std::to_string(done) + "/" + std::to_string(total));
  };
}

}  // namespace

double learnedK(const std::filesystem::path& learned_dir) {
  const auto file = learned_dir / "vision_tuning.yaml";
  if (!std::filesystem::exists(file)) return 1.3;
  const YAML::Node node = YAML::LoadFile(file.string());
  if (node["mser_sift"] && node["mser_sift"]["k"]) return node["mser_sift"]["k"].as<double>();
  // The chosen option was max_axis: the best K among the K sqrt candidates.
  double best_k = 1.3, best = -1;
  for (const YAML::Node& c : node["mser_sift_candidates"]) {
    if (!c["k"]) continue;
    const double a = c["validation_tp_rate"].as<double>() + c["validation_tn_rate"].as<double>();
    if (a > best) {
      best = a;
      best_k = c["k"].as<double>();
    }
  }
  return best_k;
}

bool learnedKnownPlaces(const std::filesystem::path& learned_dir) {
  const auto file = learned_dir / "vision_tuning.yaml";
  if (!std::filesystem::exists(file)) return false;
  const YAML::Node node = YAML::LoadFile(file.string());
  return node["mser_sift"] && node["mser_sift"]["known_place_votes"] &&
         node["mser_sift"]["known_place_votes"].as<bool>();
}

features::MserSiftParameters learnedMserSiftParameters(const std::filesystem::path& learned_dir) {
  const auto file = learned_dir / "mser_sift_database.bin";
  if (!std::filesystem::exists(file)) return mserParameters("k_sqrt", learnedK(learned_dir));
  const features::DescriptorDatabase database = features::DescriptorDatabase::load(file);
  features::MserSiftParameters p;
  cuefusion::ParameterReader::read(YAML::Load(database.extractor_yaml), file.string(), p);
  return p;
}

features::FernParameters learnedFernParameters(const std::filesystem::path& learned_dir) {
  const auto file = learned_dir / "fern_model.bin";
  if (!std::filesystem::exists(file)) return {};
  return features::FernClassifier::load(file).parameters();
}

ExperimentRun::ExperimentRun(std::uint64_t seed, std::filesystem::path learned_dir,
                             std::function<void(const std::string&)> log)
    : seed_(seed), learned_dir_(std::move(learned_dir)), log_(std::move(log)) {}

const std::vector<VisionSample>& ExperimentRun::training() {
  if (!training_) {
    DatasetSpec spec = trainingSpec(learnedSeed(learned_dir_));
    spec.masks = false;
    training_ = renderDataset(spec, progressOf(*this, "render training"));
  }
  return *training_;
}

const std::vector<VisionSample>& ExperimentRun::validation() {
  if (!validation_) {
    DatasetSpec spec = validationSpec(learnedSeed(learned_dir_));
    spec.masks = false;
    validation_ = renderDataset(spec, progressOf(*this, "render validation"));
  }
  return *validation_;
}

const std::vector<VisionSample>& ExperimentRun::test() {
  if (!test_) test_ = renderDataset(testSpec(seed_), progressOf(*this, "render test"));
  return *test_;
}

std::unique_ptr<Recognizer> ExperimentRun::loadLearned(Method method, int* threshold) {
  if (method == Method::fern) {
    auto ferns = features::FernClassifier::load(learned_dir_ / "fern_model.bin");
    if (threshold) *threshold = ferns.parameters().match_threshold;
    return std::make_unique<FernRecognizer>(std::move(ferns));
  }
  const auto file = learned_dir_ / (method == Method::mser_sift ? "mser_sift_database.bin"
                                                                : "dog_sift_database.bin");
  auto database = features::DescriptorDatabase::load(file);
  if (threshold) *threshold = database.match_threshold;
  return std::make_unique<SiftRecognizer>(std::move(database));
}

std::unique_ptr<Recognizer> ExperimentRun::trainMser(const std::string& sigma_option, double k,
                                                     int* threshold) {
  auto recognizer = std::make_unique<SiftRecognizer>(
      mserParameters(sigma_option, k, learnedMserSiftParameters(learned_dir_).mser),
      features::DatabaseTrainingParameters{});
  recognizer->train(labelledImages(training(), learnedKnownPlaces(learned_dir_)));
  // Tuned as `learn vision` does: match rule and threshold on the validation set.
  const SiftTuning tuned =
      tuneSift(*recognizer, validation(), BootstrapOptions{}.max_threshold, SiftTuningGrid{},
               progressOf(*this, "validation " + sigma_option));
  if (threshold) *threshold = tuned.threshold;
  return recognizer;
}

std::vector<ImageEvidence> ExperimentRun::evidence(Recognizer& recognizer,
                                                   const std::vector<VisionSample>& set,
                                                   const std::string& what) {
  return collectEvidence(recognizer, set, progressOf(*this, what));
}

Stat ExperimentRun::trainingTime(Method method, int images) {
  const auto& set = training();
  std::vector<double> ms;
  const int n = std::min<int>(images, static_cast<int>(set.size()));
  // The learned configurations, read once: the FERN one comes from loading its whole model.
  const features::MserSiftParameters mser = learnedMserSiftParameters(learned_dir_);
  const features::FernParameters fern =
      method == Method::fern ? learnedFernParameters(learned_dir_) : features::FernParameters{};
  // Alternate positives and negatives so a short run sees both kinds of image.
  for (int i = 0; i < n; ++i) {
    const std::size_t index = (i % 2 == 0) ? static_cast<std::size_t>(i / 2)
                                           : set.size() / 2 + static_cast<std::size_t>(i / 2);
    const std::vector<features::LabelledImage> one = labelledImages({set[index]});
    std::unique_ptr<Recognizer> r;
    if (method == Method::mser_sift)
      r = std::make_unique<SiftRecognizer>(mser, features::DatabaseTrainingParameters{});
    else if (method == Method::sift)
      r = std::make_unique<SiftRecognizer>(cappedDogParameters(),
                                           features::DatabaseTrainingParameters{});
    else
      r = std::make_unique<FernRecognizer>(fern);
    const auto start = std::chrono::steady_clock::now();
    r->train(one);
    const auto stop = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    log("train " + toString(method) + ": " + std::to_string(i + 1) + "/" + std::to_string(n));
  }
  return statOf(ms);
}

ProtocolResult ExperimentRun::protocol(const std::vector<ImageEvidence>& evidence,
                                       int threshold) const {
  return runProtocol(evidence, threshold, 200, 10, seed_ * 7919 + 17);
}

void plotThresholdCurve(const std::vector<Confusion>& by_threshold, int chosen,
                        const std::filesystem::path& png) {
  const int w = 640, h = 400, left = 60, right = 20, top = 30, bottom = 50;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const int n = static_cast<int>(by_threshold.size());
  auto px = [&](int t) { return left + (w - left - right) * (t - 1) / std::max(1, n - 1); };
  auto py = [&](double rate) { return static_cast<int>(top + (h - top - bottom) * (1.0 - rate)); };
  for (int g = 0; g <= 10; ++g) {
    const int y = py(g / 10.0);
    cv::line(img, {left, y}, {w - right, y}, cv::Scalar(225, 225, 225));
    cv::putText(img, std::to_string(g * 10), {10, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0));
  }
  for (int t = 1; t <= n; ++t)
    cv::putText(img, std::to_string(t), {px(t) - 5, h - bottom + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0));
  cv::rectangle(img, {left, top}, {w - right, h - bottom}, cv::Scalar(0, 0, 0));
  cv::line(img, {px(chosen), top}, {px(chosen), h - bottom}, cv::Scalar(160, 160, 160), 1,
           cv::LINE_AA);
  auto curve = [&](auto rate, const cv::Scalar& color) {
    for (int t = 1; t < n; ++t)
      cv::line(img, {px(t), py(rate(by_threshold[static_cast<std::size_t>(t - 1)]))},
               {px(t + 1), py(rate(by_threshold[static_cast<std::size_t>(t)]))}, color, 2,
               cv::LINE_AA);
  };
  curve([](const Confusion& c) { return c.tpRate(); }, cv::Scalar(40, 40, 220));
  curve([](const Confusion& c) { return c.tnRate(); }, cv::Scalar(200, 90, 30));
  curve([](const Confusion& c) { return c.accuracy(); }, cv::Scalar(40, 150, 40));
  cv::putText(img, "accuracy (%) vs match threshold: red TP, blue TN, green mean", {left, 20},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
  cv::putText(img, "obstacle matches (threshold)", {w / 2 - 100, h - 12}, cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(0, 0, 0));
  if (!cv::imwrite(png.string(), img)) throw Error(png.string() + ": cannot write the plot");
}

}  // namespace cuefusion::vision
