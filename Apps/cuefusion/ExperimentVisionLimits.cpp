// cuefusion experiment vision-limits: what limits the learned MSER-SIFT (or DoG-SIFT)
// classifier, per image — frames on the robot boxes, obstacle matches that survive each step of
// the match rule, and what the false-positive groups on images without obstacles are.
// A measuring tool: it changes nothing and tunes nothing.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Framework/Error.h"
#include "Modules/Perception/Features/ObstacleGeometry.h"
#include "Modules/Perception/VisionLearning/VisionExperiments.h"

namespace cuefusion::app {
namespace {

using features::FeatureDetection;
using features::FeatureLabel;
using features::MatchRule;

bool onAny(const cv::KeyPoint& p, const std::vector<cv::Rect>& boxes) {
  for (const cv::Rect& b : boxes)
    if (b.contains(cv::Point(static_cast<int>(p.pt.x), static_cast<int>(p.pt.y)))) return true;
  return false;
}

/// Obstacle-labelled keypoints on / off the robot boxes under a rule (labels recomputed).
struct Counts {
  int on = 0;
  int off = 0;
};

Counts countLabels(const FeatureDetection& d, const std::vector<cv::Rect>& boxes) {
  Counts c;
  for (std::size_t k = 0; k < d.labels.size(); ++k)
    if (d.labels[k] == FeatureLabel::obstacle)
      (onAny(d.features.keypoints[k], boxes) ? c.on : c.off)++;
  return c;
}

int runVisionLimits(const std::vector<std::string>& argv) {
  Arguments args("experiment vision-limits",
                 "Measures what limits the learned SIFT classifier on a rendered set: per image\n"
                 "the frames on the robot boxes, the obstacle matches left after each step of\n"
                 "the learned rule (plain nearest neighbour, ratio margin and distance limit,\n"
                 "vote consistency), the groups and their geometric plausibility.");
  args.standard()
      .option("seed", "N", "seed of the image set", "1")
      .option("set", "NAME", "validation or test", "test")
      .option("method", "NAME", "mser_sift or sift", "mser_sift")
      .flag("verbose", "one line per image");
  if (!args.parse(argv)) return 0;
  const std::string set = args.get("set");
  if (set != "validation" && set != "test")
    throw UsageError("experiment vision-limits: --set must be validation or test");
  const std::string method = args.get("method");
  if (method != "mser_sift" && method != "sift")
    throw UsageError("experiment vision-limits: --method must be mser_sift or sift");
  const auto learned = std::filesystem::path(args.get("config")) / "Learned";
  vision::ExperimentRun run(
      static_cast<std::uint64_t>(args.getInt("seed")), learned,
      [](const std::string& line) { std::cerr << "experiment vision-limits: " << line << "\n"; });
  const auto& samples = set == "test" ? run.test() : run.validation();
  auto database = features::DescriptorDatabase::load(
      learned / (method == "mser_sift" ? "mser_sift_database.bin" : "dog_sift_database.bin"));
  vision::SiftRecognizer recognizer(database);
  const MatchRule learned_rule = recognizer.database().rule;
  const int threshold = recognizer.database().match_threshold;
  const bool verbose = args.has("verbose");
  std::printf(
      "rule: ratio %.2f, max distance %.0f, vote tolerance %.2f, max distance "
      "disagreement %.2f, threshold %d\n",
      learned_rule.ratio, learned_rule.max_distance, learned_rule.vote_tolerance,
      learned_rule.max_distance_disagreement, threshold);
  {
    int obstacle_rows = 0, voted_rows = 0;
    for (int r = 0; r < recognizer.database().size(); ++r) {
      if (recognizer.database().labels()[static_cast<std::size_t>(r)] != FeatureLabel::obstacle)
        continue;
      ++obstacle_rows;
      voted_rows += recognizer.database().votes()[static_cast<std::size_t>(r)].valid() ? 1 : 0;
    }
    std::printf("database: %d rows, %d obstacle rows, %d of them with a vote\n",
                recognizer.database().size(), obstacle_rows, voted_rows);
  }
  const MatchRule plain{1.0, 0.0, 0.0, 0.0};
  const MatchRule margin{learned_rule.ratio, learned_rule.max_distance, 0.0, 0.0};
  MatchRule voted = learned_rule;
  voted.max_distance_disagreement = 0.0;
  const std::vector<double> disagreements{1.8, 1.5, 1.3, 1.2};

  // Positives: why missed; negatives: what fires.
  std::map<std::string, int> missed;
  int positives = 0, negatives = 0, tp = 0, tn = 0;
  long frames_total = 0, frames_on = 0;
  std::vector<int> frames_on_hist(6, 0), matches_on_hist(6, 0);
  int fp_groups = 0, fp_singletons = 0;
  std::vector<int> fp_plausible(disagreements.size(), 0),
      fp_images_plausible(disagreements.size(), 0);
  std::vector<int> tp_plausible(disagreements.size(), 0);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const vision::VisionSample& s = samples[i];
    const vision::ImageCamera camera = vision::cameraOf(s);
    FeatureDetection d = recognizer.detect(s.bgr);
    int on = 0;
    for (const cv::KeyPoint& p : d.features.keypoints) on += onAny(p, s.target_boxes) ? 1 : 0;
    features::labelAndGroup(d, recognizer.database(), plain, recognizer.grouping());
    const Counts c_plain = countLabels(d, s.target_boxes);
    features::labelAndGroup(d, recognizer.database(), margin, recognizer.grouping());
    const Counts c_margin = countLabels(d, s.target_boxes);
    features::labelAndGroup(d, recognizer.database(), voted, recognizer.grouping());
    const Counts c_voted = countLabels(d, s.target_boxes);
    int target = 0, any = 0, big = 0, singles = 0;
    std::vector<int> plausible(disagreements.size(), 0), target_plausible(disagreements.size(), 0);
    for (const features::FeatureGroup& g : d.groups) {
      any = std::max(any, g.matches());
      bool on_target = false;
      for (const cv::Rect& b : s.target_boxes)
        on_target = on_target || vision::groupOnBox(g.box, b);
      if (on_target) target = std::max(target, g.matches());
      if (g.matches() < threshold) continue;
      ++big;
      singles += g.matches() == 1 ? 1 : 0;
      for (std::size_t k = 0; k < disagreements.size(); ++k) {
        MatchRule r = voted;
        r.max_distance_disagreement = disagreements[k];
        if (features::plausibleGroup(g, r, camera.matrix, camera.info)) {
          ++plausible[k];
          if (on_target) ++target_plausible[k];
        }
      }
    }
    std::string why;
    if (s.has_obstacle) {
      ++positives;
      frames_total += static_cast<long>(d.features.size());
      frames_on += on;
      frames_on_hist[static_cast<std::size_t>(std::min(on / 5, 5))]++;
      matches_on_hist[static_cast<std::size_t>(std::min(c_voted.on, 5))]++;
      if (target >= threshold) {
        ++tp;
        for (std::size_t k = 0; k < disagreements.size(); ++k)
          tp_plausible[k] += target_plausible[k] > 0 ? 1 : 0;
      } else {
        why = on == 0            ? "no frame on a robot"
              : c_plain.on == 0  ? "frames, but no plain-NN obstacle match"
              : c_margin.on == 0 ? "matches lost to ratio/limit"
              : c_voted.on == 0  ? "matches lost to vote consistency"
                                 : "match on box, group not on box / below threshold";
        missed[why]++;
      }
    } else {
      ++negatives;
      if (any < threshold) ++tn;
      fp_groups += big;
      fp_singletons += singles;
      for (std::size_t k = 0; k < disagreements.size(); ++k) {
        fp_plausible[k] += plausible[k];
        fp_images_plausible[k] += plausible[k] > 0 ? 1 : 0;
      }
    }
    if (verbose)
      std::printf(
          "%3zu %s room %2d frames %4d on-box %3d | obstacle on/off: plain %3d/%3d "
          "margin %2d/%2d voted %2d/%2d | groups>=t %d (single %d) target %d any %d "
          "plausible@1.8/1.5/1.3/1.2 %d/%d/%d/%d %s\n",
          i, s.has_obstacle ? "POS" : "neg", s.room, d.features.size(), on, c_plain.on, c_plain.off,
          c_margin.on, c_margin.off, c_voted.on, c_voted.off, big, singles, target, any,
          plausible[0], plausible[1], plausible[2], plausible[3], why.c_str());
  }
  std::printf("\n%s set, %d positives, %d negatives (rule without the geometric check)\n",
              set.c_str(), positives, negatives);
  std::printf("TP %d (%.1f %%), TN %d (%.1f %%)\n", tp, 100.0 * tp / std::max(1, positives), tn,
              100.0 * tn / std::max(1, negatives));
  std::printf("positives: %.1f frames per image, %.1f on robot boxes\n",
              static_cast<double>(frames_total) / std::max(1, positives),
              static_cast<double>(frames_on) / std::max(1, positives));
  std::printf(
      "frames on boxes per positive image: 0-4 %d, 5-9 %d, 10-14 %d, 15-19 %d, 20-24 %d, "
      ">=25 %d\n",
      frames_on_hist[0], frames_on_hist[1], frames_on_hist[2], frames_on_hist[3], frames_on_hist[4],
      frames_on_hist[5]);
  std::printf("obstacle matches on boxes after the rule: 0 %d, 1 %d, 2 %d, 3 %d, 4 %d, >=5 %d\n",
              matches_on_hist[0], matches_on_hist[1], matches_on_hist[2], matches_on_hist[3],
              matches_on_hist[4], matches_on_hist[5]);
  std::printf("missed positives:\n");
  for (const auto& [why, n] : missed) std::printf("  %3d %s\n", n, why.c_str());
  std::printf("negatives: %d groups >= threshold (%d single matches)\n", fp_groups, fp_singletons);
  for (std::size_t k = 0; k < disagreements.size(); ++k)
    std::printf(
        "  geometric check %.1f: %d of those groups plausible, %d negative images still "
        "fire (TN would be %.1f %%); TP images keeping a plausible target group %d of %d\n",
        disagreements[k], fp_plausible[k], fp_images_plausible[k],
        100.0 * (negatives - fp_images_plausible[k]) / std::max(1, negatives), tp_plausible[k], tp);
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(ExperimentVisionLimits, "experiment vision-limits",
                  "what limits the learned SIFT classifier, per image (frames, matches per rule "
                  "step, false-positive groups)",
                  cuefusion::app::runVisionLimits)
