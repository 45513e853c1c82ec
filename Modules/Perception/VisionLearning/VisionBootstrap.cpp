#include "Modules/Perception/VisionLearning/VisionBootstrap.h"

#include <yaml-cpp/yaml.h>
#include <fstream>
#include <memory>
#include <sstream>

#include "Framework/Error.h"
#include "Modules/Perception/Color/ColorTable.h"

namespace cuefusion::vision {
namespace {

void say(const BootstrapOptions& o, const std::string& line) {
  if (o.log) o.log(line);
}

std::function<void(int, int)> progressOf(const BootstrapOptions& o, const std::string& what) {
  if (!o.log) return {};
  return [&o, what](int done, int total) {
    if (done == total || done % 25 == 0)
      o.log(what + ": " + std::to_string(done) + "/" + std::to_string(total));
  };
}

std::string percent(double rate) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100.0 * rate << " %";
  return s.str();
}

std::string describe(const TunedCandidate& c) {
  std::ostringstream s;
  s << c.method;
  if (!c.sigma_option.empty()) s << " " << c.sigma_option;
  if (c.sigma_option == "k_sqrt") s << " K=" << c.k;
  if (c.mser_delta > 0) s << " delta=" << c.mser_delta << " min_area=" << c.mser_min_area;
  if (c.method != "fern") s << (c.known_places ? " known-place votes" : "");
  if (c.method != "fern")
    s << " ratio=" << c.rule.ratio << " max_distance=" << c.rule.max_distance
      << " vote_tolerance=" << c.rule.vote_tolerance
      << " max_distance_disagreement=" << c.rule.max_distance_disagreement;
  else
    s << " views=" << c.fern_views << " decision_log_odds=" << c.decision_log_odds;
  s << " threshold=" << c.threshold << ": TP " << percent(c.validation.tpRate()) << ", TN "
    << percent(c.validation.tnRate());
  if (c.database_size) s << " (" << c.database_size << " descriptors)";
  return s.str();
}

void writeCandidate(YAML::Emitter& out, const TunedCandidate& c) {
  out << YAML::BeginMap;
  if (!c.sigma_option.empty()) out << YAML::Key << "sigma_option" << YAML::Value << c.sigma_option;
  if (c.sigma_option == "k_sqrt") out << YAML::Key << "k" << YAML::Value << c.k;
  if (c.mser_delta > 0) {
    out << YAML::Key << "mser_delta" << YAML::Value << c.mser_delta;
    out << YAML::Key << "mser_min_area" << YAML::Value << c.mser_min_area;
  }
  if (c.method == "fern") {
    out << YAML::Key << "training_views" << YAML::Value << c.fern_views;
    out << YAML::Key << "decision_log_odds" << YAML::Value << c.decision_log_odds;
  } else {
    out << YAML::Key << "known_place_votes" << YAML::Value << c.known_places;
    out << YAML::Key << "match_ratio" << YAML::Value << c.rule.ratio;
    out << YAML::Key << "max_match_distance" << YAML::Value << c.rule.max_distance;
    out << YAML::Key << "vote_tolerance" << YAML::Value << c.rule.vote_tolerance;
    out << YAML::Key << "max_distance_disagreement" << YAML::Value
        << c.rule.max_distance_disagreement;
  }
  out << YAML::Key << "threshold" << YAML::Value << c.threshold;
  out << YAML::Key << "validation_tp_rate" << YAML::Value << c.validation.tpRate();
  out << YAML::Key << "validation_tn_rate" << YAML::Value << c.validation.tnRate();
  if (c.database_size) out << YAML::Key << "database_size" << YAML::Value << c.database_size;
  out << YAML::EndMap;
}

/// One set of the paper's protocol: `per_class` images with and as many without obstacles; the
/// sets of one seed never share rooms (seed * 1000 + set).
DatasetSpec protocolSpec(const char* name, int per_class, std::uint64_t seed, int set, bool masks) {
  DatasetSpec s;
  s.name = name;
  s.with_obstacles = per_class;
  s.without_obstacles = per_class;
  s.seed = seed * 1000 + static_cast<std::uint64_t>(set);
  s.masks = masks;
  return s;
}

/// Keeps a candidate and its model when it beats the best so far on validation (ties keep
/// the earlier one).
template <class Model>
void keepIfBetter(const TunedCandidate& candidate, std::unique_ptr<Model>& model,
                  double& best_accuracy, TunedCandidate& best, std::unique_ptr<Model>& chosen) {
  if (candidate.validation.accuracy() > best_accuracy + 1e-12) {
    best_accuracy = candidate.validation.accuracy();
    best = candidate;
    chosen = std::move(model);
  }
}

}  // namespace

DatasetSpec trainingSpec(std::uint64_t seed) { return protocolSpec("training", 30, seed, 1, true); }

DatasetSpec validationSpec(std::uint64_t seed) {
  return protocolSpec("validation", 50, seed, 2, true);
}

DatasetSpec testSpec(std::uint64_t seed) { return protocolSpec("test", 150, seed, 3, false); }

features::DogSiftParameters cappedDogParameters() {
  features::DogSiftParameters p;
  p.nfeatures = 200;
  return p;
}

features::MserSiftParameters mserParameters(const std::string& sigma_option, double k,
                                            const features::MserParameters& mser) {
  features::MserSiftParameters p;
  p.mser = mser;
  p.sigma_option = sigma_option;
  if (sigma_option == "k_sqrt") p.k = k;
  return p;
}

BootstrapResult runBootstrap(const BootstrapOptions& o, const std::filesystem::path& learned_dir) {
  BootstrapResult result;
  std::filesystem::create_directories(learned_dir);
  const std::vector<VisionSample> training =
      renderDataset(trainingSpec(o.seed), progressOf(o, "render training"));
  const std::vector<VisionSample> validation =
      renderDataset(validationSpec(o.seed), progressOf(o, "render validation"));
  const std::vector<features::LabelledImage> train_images = labelledImages(training);
  const std::vector<features::LabelledImage> train_images_known = labelledImages(training, true);
  auto imagesFor = [&](bool known) -> const std::vector<features::LabelledImage>& {
    return known ? train_images_known : train_images;
  };

  // Colour map from the training masks, checked on the validation masks.
  ColorTableLearner learner;
  for (const VisionSample& s : training) learner.addBgr(s.bgr, s.class_mask);
  const ColorTable table = learner.learn(o.color);
  result.color_cells = table.labelledCells();
  long agree = 0, total = 0;
  for (const VisionSample& s : validation) {
    cv::Mat labels;
    table.classifyBgr(s.bgr, labels);
    for (int r = 0; r < labels.rows; r += 2)
      for (int c = 0; c < labels.cols; c += 2) {
        const auto truth = s.class_mask.at<std::uint8_t>(r, c);
        if (truth == static_cast<std::uint8_t>(ColorClass::unknown)) continue;
        ++total;
        agree += labels.at<std::uint8_t>(r, c) == truth ? 1 : 0;
      }
  }
  result.color_pixel_accuracy = total ? static_cast<double>(agree) / static_cast<double>(total) : 0;
  table.save(learned_dir / "color_map.bin");
  result.files.push_back("color_map.bin");
  say(o, "colour map: " + std::to_string(result.color_cells) +
             " labelled cells, validation pixels " + percent(result.color_pixel_accuracy) +
             " as their mask");

  // MSER-SIFT: every sigma option and K, threshold tuned on the validation set.
  struct Option {
    std::string sigma;
    double k;
    bool known;
    features::MserParameters mser;
  };
  std::vector<Option> options;
  for (const auto& [delta, min_area] : o.mser_delta_min_area) {
    features::MserParameters mser;
    mser.delta = delta;
    mser.min_area = min_area;
    for (bool known : o.known_place_votes) {
      for (double k : o.k_grid) options.push_back({"k_sqrt", k, known, mser});
      options.push_back({"max_axis", 0.0, known, mser});
    }
  }
  double best_accuracy = -1.0;
  std::unique_ptr<SiftRecognizer> best;
  for (const Option& option : options) {
    auto recognizer = std::make_unique<SiftRecognizer>(
        mserParameters(option.sigma, option.k, option.mser), o.database);
    recognizer->train(imagesFor(option.known));
    const SiftTuning tuned = tuneSift(*recognizer, validation, o.max_threshold, o.sift_grid);
    TunedCandidate c{"mser_sift",
                     option.sigma,
                     option.k,
                     tuned.threshold,
                     tuned.validation,
                     recognizer->database().size(),
                     tuned.rule,
                     0.0,
                     option.known,
                     option.mser.delta,
                     option.mser.min_area};
    say(o, describe(c));
    result.mser_candidates.push_back(c);
    keepIfBetter(c, recognizer, best_accuracy, result.mser_sift, best);
  }
  best->save((learned_dir / "mser_sift_database.bin").string());
  result.files.push_back("mser_sift_database.bin");

  // DoG-SIFT baseline: the same databases and classifier, threshold tuned the same way.
  {
    double best_sift = -1.0;
    std::unique_ptr<SiftRecognizer> chosen;
    for (bool known : o.known_place_votes) {
      auto sift = std::make_unique<SiftRecognizer>(o.dog, o.database);
      sift->train(imagesFor(known));
      const SiftTuning tuned = tuneSift(*sift, validation, o.max_threshold, o.sift_grid,
                                        progressOf(o, "sift validation"));
      const TunedCandidate c{
          "sift",     "",  0.0,  tuned.threshold, tuned.validation, sift->database().size(),
          tuned.rule, 0.0, known};
      say(o, describe(c));
      keepIfBetter(c, sift, best_sift, result.sift, chosen);
    }
    chosen->save((learned_dir / "dog_sift_database.bin").string());
    result.files.push_back("dog_sift_database.bin");
  }

  // FERN baseline: trained once per view count; its decision log-odds and threshold are tuned
  // on the validation set from one pass (both are stored in the model).
  if (o.train_fern) {
    double best_fern = -1.0;
    std::unique_ptr<FernRecognizer> chosen;
    for (const int views : o.fern_views) {
      features::FernParameters parameters = o.fern;
      parameters.training_views = views;
      auto ferns = std::make_unique<FernRecognizer>(parameters);
      ferns->train(train_images);
      const FernTuning tuned =
          tuneFern(*ferns, validation, o.max_threshold, progressOf(o, "fern validation"));
      TunedCandidate c{
          "fern", "", 0.0, tuned.threshold, tuned.validation, 0, {}, tuned.decision_log_odds,
          false,  0,  0};
      c.fern_views = views;
      say(o, describe(c));
      result.fern_candidates.push_back(c);
      keepIfBetter(c, ferns, best_fern, result.fern, chosen);
    }
    if (!chosen) throw Error("learn vision: no FERN view count to try");
    chosen->save((learned_dir / "fern_model.bin").string());
    result.files.push_back("fern_model.bin");
  }

  YAML::Emitter out;
  out << YAML::Comment("Written by `cuefusion learn vision`; validation = 50 + 50 images.");
  out << YAML::BeginMap;
  out << YAML::Key << "seed" << YAML::Value << o.seed;
  out << YAML::Key << "color_map" << YAML::Value << YAML::BeginMap << YAML::Key << "labelled_cells"
      << YAML::Value << result.color_cells << YAML::Key << "validation_pixel_accuracy"
      << YAML::Value << result.color_pixel_accuracy << YAML::EndMap;
  out << YAML::Key << "mser_sift" << YAML::Value;
  writeCandidate(out, result.mser_sift);
  out << YAML::Key << "mser_sift_candidates" << YAML::Value << YAML::BeginSeq;
  for (const TunedCandidate& c : result.mser_candidates) writeCandidate(out, c);
  out << YAML::EndSeq;
  out << YAML::Key << "sift" << YAML::Value;
  writeCandidate(out, result.sift);
  if (o.train_fern) {
    out << YAML::Key << "fern" << YAML::Value;
    writeCandidate(out, result.fern);
    out << YAML::Key << "fern_candidates" << YAML::Value << YAML::BeginSeq;
    for (const TunedCandidate& c : result.fern_candidates) writeCandidate(out, c);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  {
    std::ofstream file(learned_dir / "vision_tuning.yaml");
    if (!file) throw Error((learned_dir / "vision_tuning.yaml").string() + ": cannot write");
    file << out.c_str() << "\n";
  }
  result.files.push_back("vision_tuning.yaml");
  say(o, "chose " + describe(result.mser_sift));
  return result;
}

}  // namespace cuefusion::vision
