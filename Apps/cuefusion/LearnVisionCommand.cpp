// cuefusion learn vision: bootstrap learning of the colour map and the feature databases.
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Modules/Perception/Features/FernClassifier.h"
#include "Modules/Perception/VisionLearning/VisionBootstrap.h"

namespace cuefusion::app {
namespace {

nlohmann::json toJson(const vision::TunedCandidate& c) {
  nlohmann::json j{{"threshold", c.threshold},
                   {"validation_tp_rate", c.validation.tpRate()},
                   {"validation_tn_rate", c.validation.tnRate()}};
  if (!c.sigma_option.empty()) j["sigma_option"] = c.sigma_option;
  if (c.sigma_option == "k_sqrt") j["k"] = c.k;
  if (c.database_size) j["database_size"] = c.database_size;
  if (c.mser_delta > 0) {
    j["mser_delta"] = c.mser_delta;
    j["mser_min_area"] = c.mser_min_area;
  }
  if (c.method != "fern") j["known_place_votes"] = c.known_places;
  if (c.method == "fern") j["training_views"] = c.fern_views;
  return j;
}

int runLearnVision(const std::vector<std::string>& argv) {
  Arguments args("learn vision",
                 "Bootstrap learning (paper 4.1-4.2): renders 30 + 30 training and 50 + 50\n"
                 "validation images in Sim2D rooms with robots at known places, learns the colour\n"
                 "map from the class masks, builds the MSER-SIFT, DoG-SIFT and FERN models, tunes\n"
                 "the sigma option, K and the match thresholds on the validation set and writes\n"
                 "Config/Learned/ (identical files for the same seed).");
  args.standard()
      .option("seed", "N", "seed of the rendered scenes", "1")
      .option("scenario", "NAME", "scene family (only 'training' exists)", "training")
      .option("out", "DIR", "write here instead of CONFIG/Learned")
      .option("known-place-votes", "WHICH",
              "databases without (no), with (yes) or both (validation chooses) votes from the "
              "robots' known places",
              "both")
      .option("mser-regions", "D:A[,D:A...]",
              "MSER-SIFT's MSER delta:smallest area (pixels) candidates", "5:60,4:30,3:30")
      .option("fern-views", "N[,N...]",
              "FERN's random affine views per training keypoint; with several, validation "
              "chooses",
              std::to_string(features::FernParameters{}.training_views))
      .flag("no-fern", "skip the FERN baseline");
  if (!args.parse(argv)) return 0;
  if (args.get("scenario") != "training")
    throw UsageError("learn vision: unknown --scenario '" + args.get("scenario") +
                     "' (only 'training' generates vision training scenes)");
  const int seed = args.getInt("seed");
  if (seed < 0) throw UsageError("learn vision: --seed must be >= 0");
  vision::BootstrapOptions options;
  options.seed = static_cast<std::uint64_t>(seed);
  options.train_fern = !args.has("no-fern");
  options.mser_delta_min_area.clear();
  {
    for (const std::string& item : args.getList("mser-regions")) {
      int delta = 0, area = 0;
      char colon = 0;
      std::istringstream one(item);
      if (!(one >> delta >> colon >> area) || colon != ':' || delta < 1 || area < 1 || !one.eof())
        throw UsageError("learn vision: --mser-regions: '" + item +
                         "' is not DELTA:AREA with both >= 1");
      options.mser_delta_min_area.emplace_back(delta, area);
    }
    if (options.mser_delta_min_area.empty())
      throw UsageError("learn vision: --mser-regions is empty");
  }
  options.fern_views.clear();
  {
    for (const std::string& item : args.getList("fern-views")) {
      int views = 0;
      std::istringstream one(item);
      if (!(one >> views) || views < 0 || !one.eof())
        throw UsageError("learn vision: --fern-views: '" + item + "' is not a count >= 0");
      options.fern_views.push_back(views);
    }
    if (options.fern_views.empty()) throw UsageError("learn vision: --fern-views is empty");
  }
  const std::string known = args.get("known-place-votes");
  if (known == "no")
    options.known_place_votes = {false};
  else if (known == "yes")
    options.known_place_votes = {true};
  else if (known != "both")
    throw UsageError("learn vision: --known-place-votes must be no, yes or both");
  options.log = [](const std::string& line) { std::cerr << "learn vision: " << line << "\n"; };
  const std::filesystem::path out = args.has("out")
                                        ? std::filesystem::path(args.get("out"))
                                        : std::filesystem::path(args.get("config")) / "Learned";
  const vision::BootstrapResult r = vision::runBootstrap(options, out);
  if (args.has("json")) {
    nlohmann::json candidates = nlohmann::json::array();
    for (const auto& c : r.mser_candidates) candidates.push_back(toJson(c));
    nlohmann::json j{{"seed", seed},
                     {"out", out.string()},
                     {"files", r.files},
                     {"color_map",
                      {{"labelled_cells", r.color_cells},
                       {"validation_pixel_accuracy", r.color_pixel_accuracy}}},
                     {"mser_sift", toJson(r.mser_sift)},
                     {"mser_sift_candidates", candidates},
                     {"sift", toJson(r.sift)}};
    if (options.train_fern) {
      nlohmann::json ferns = nlohmann::json::array();
      for (const auto& c : r.fern_candidates) ferns.push_back(toJson(c));
      j["fern"] = toJson(r.fern);
      j["fern_candidates"] = ferns;
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "learn vision (seed " << seed << ") wrote to " << out.string() << ":";
  for (const auto& f : r.files) std::cout << " " << f;
  std::cout << "\n  colour map: " << r.color_cells << " labelled cells, "
            << 100.0 * r.color_pixel_accuracy << " % of validation pixels as their mask\n";
  std::cout << "  MSER-SIFT candidates (validation 50 + 50):\n";
  for (const auto& c : r.mser_candidates)
    std::cout << "    " << c.sigma_option << (c.sigma_option == "k_sqrt" ? " K=" : "")
              << (c.sigma_option == "k_sqrt" ? std::to_string(c.k).substr(0, 4) : "") << " delta "
              << c.mser_delta << " min area " << c.mser_min_area
              << (c.known_places ? " known-place votes" : "") << " threshold " << c.threshold
              << ": TP " << 100.0 * c.validation.tpRate() << " %, TN "
              << 100.0 * c.validation.tnRate() << " %\n";
  std::cout << "  chosen: " << r.mser_sift.sigma_option;
  if (r.mser_sift.sigma_option == "k_sqrt") std::cout << " K=" << r.mser_sift.k;
  std::cout << ", threshold " << r.mser_sift.threshold << "\n";
  std::cout << "  SIFT threshold " << r.sift.threshold << ": TP "
            << 100.0 * r.sift.validation.tpRate() << " %, TN " << 100.0 * r.sift.validation.tnRate()
            << " %\n";
  if (options.train_fern) {
    for (const auto& c : r.fern_candidates)
      std::cout << "    FERN " << c.fern_views << " views, threshold " << c.threshold << ": TP "
                << 100.0 * c.validation.tpRate() << " %, TN " << 100.0 * c.validation.tnRate()
                << " %\n";
    std::cout << "  FERN chosen: " << r.fern.fern_views << " views, threshold " << r.fern.threshold
              << ": TP " << 100.0 * r.fern.validation.tpRate() << " %, TN "
              << 100.0 * r.fern.validation.tnRate() << " %\n";
  }
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(LearnVision, "learn vision",
                  "bootstrap-learn the colour map and feature databases in Sim2D",
                  cuefusion::app::runLearnVision)
