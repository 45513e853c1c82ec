// cuefusion learn vision: bootstrap learning of the colour map and the feature databases.
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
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
    if (options.train_fern) j["fern"] = toJson(r.fern);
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
              << (c.sigma_option == "k_sqrt" ? std::to_string(c.k).substr(0, 4) : "")
              << " threshold " << c.threshold << ": TP " << 100.0 * c.validation.tpRate()
              << " %, TN " << 100.0 * c.validation.tnRate() << " %\n";
  std::cout << "  chosen: " << r.mser_sift.sigma_option;
  if (r.mser_sift.sigma_option == "k_sqrt") std::cout << " K=" << r.mser_sift.k;
  std::cout << ", threshold " << r.mser_sift.threshold << "\n";
  std::cout << "  SIFT threshold " << r.sift.threshold << ": TP "
            << 100.0 * r.sift.validation.tpRate() << " %, TN " << 100.0 * r.sift.validation.tnRate()
            << " %\n";
  if (options.train_fern)
    std::cout << "  FERN threshold " << r.fern.threshold << ": TP "
              << 100.0 * r.fern.validation.tpRate() << " %, TN "
              << 100.0 * r.fern.validation.tnRate() << " %\n";
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(LearnVision, "learn vision",
                  "bootstrap-learn the colour map and feature databases in Sim2D",
                  cuefusion::app::runLearnVision)
