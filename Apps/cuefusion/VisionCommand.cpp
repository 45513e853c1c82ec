// cuefusion vision train / vision eval: MSER-SIFT on labelled real images in the RoboCup SPL
// Datasets CSV format.
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Modules/Perception/VisionLearning/VisionExperiments.h"
#include "Modules/Perception/VisionLearning/WindowEvaluation.h"

namespace cuefusion::app {
namespace {

/// The extractor learned by `learn vision` (defaults when nothing is learned).
features::MserSiftParameters learnedMser(const std::filesystem::path& config) {
  return vision::learnedMserSiftParameters(config / "Learned");
}

int runVisionTrain(const std::vector<std::string>& argv) {
  Arguments args(
      "vision train",
      "Train an MSER-SIFT database on labelled images (CSV: filename,label,x_min,y_min,\n"
      "x_max,y_max; label 0 = robot; paths relative to the CSV) and write\n"
      "DIR/mser_sift_database.bin.");
  args.standard()
      .option("labels", "CSV", "the training label file")
      .option("out", "DIR", "output directory", ".")
      .option("threshold", "N", "match threshold stored in the database", "5");
  if (!args.parse(argv)) return 0;
  if (!args.has("labels")) throw UsageError("vision train: --labels CSV is required");
  const int threshold = args.getInt("threshold");
  if (threshold < 1) throw UsageError("vision train: --threshold must be >= 1");
  const auto images = vision::readLabelledCsv(args.get("labels"));
  int robots = 0;
  for (const auto& i : images) robots += static_cast<int>(i.robots.size());
  std::cerr << "vision train: " << images.size() << " images, " << robots << " robot boxes\n";
  vision::SiftRecognizer recognizer = vision::trainOnCsv(images, learnedMser(args.get("config")));
  recognizer.setThreshold(threshold);
  std::filesystem::create_directories(args.get("out"));
  const auto file = std::filesystem::path(args.get("out")) / "mser_sift_database.bin";
  recognizer.save(file.string());
  const auto& db = recognizer.database();
  if (args.has("json")) {
    std::cout
        << nlohmann::json{{"images", images.size()},
                          {"robot_boxes", robots},
                          {"database", file.string()},
                          {"obstacle_descriptors", db.count(features::FeatureLabel::obstacle)},
                          {"background_descriptors", db.count(features::FeatureLabel::background)},
                          {"threshold", threshold}}
               .dump(2)
        << "\n";
  } else {
    std::cout << "wrote " << file.string() << ": " << db.count(features::FeatureLabel::obstacle)
              << " obstacle and " << db.count(features::FeatureLabel::background)
              << " background descriptors, threshold " << threshold << "\n";
  }
  return 0;
}

int runVisionEval(const std::vector<std::string>& argv) {
  Arguments args("vision eval",
                 "Train MSER-SIFT on one labelled CSV set and evaluate on another: every robot\n"
                 "box is a positive window, an equally sized window of the same image that\n"
                 "overlaps no robot is a negative one.");
  args.standard()
      .option("train", "CSV", "training label file")
      .option("test", "CSV", "test label file")
      .option("threshold", "N", "obstacle matches that make a window an obstacle", "5");
  if (!args.parse(argv)) return 0;
  if (!args.has("train") || !args.has("test"))
    throw UsageError("vision eval: --train CSV and --test CSV are required");
  const int threshold = args.getInt("threshold");
  if (threshold < 1) throw UsageError("vision eval: --threshold must be >= 1");
  const auto train = vision::readLabelledCsv(args.get("train"));
  const auto test = vision::readLabelledCsv(args.get("test"));
  std::cerr << "vision eval: training on " << train.size() << " images\n";
  vision::SiftRecognizer recognizer = vision::trainOnCsv(train, learnedMser(args.get("config")));
  std::cerr << "vision eval: testing on " << test.size() << " images\n";
  const vision::WindowEvaluation r = vision::evaluateWindows(recognizer, test, threshold);
  if (args.has("json")) {
    std::cout << nlohmann::json{{"tp_rate", r.tpRate()},
                                {"tn_rate", r.tnRate()},
                                {"n_pos", r.n_pos},
                                {"n_neg", r.n_neg},
                                {"unplaced_negatives", r.unplaced_negatives},
                                {"threshold", threshold},
                                {"test_ms_per_image", r.test_ms_per_image}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "robot windows: " << r.true_positives << "/" << r.n_pos << " recognised ("
              << 100.0 * r.tpRate() << " %), non-robot windows: " << r.true_negatives << "/"
              << r.n_neg << " rejected (" << 100.0 * r.tnRate() << " %), " << r.test_ms_per_image
              << " ms per image\n";
  }
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(VisionTrain, "vision train",
                  "train an MSER-SIFT database on labelled images (SPL Datasets CSV)",
                  cuefusion::app::runVisionTrain)
CUEFUSION_COMMAND(VisionEval, "vision eval",
                  "train on one labelled CSV set, evaluate robot vs non-robot windows on another",
                  cuefusion::app::runVisionEval)
