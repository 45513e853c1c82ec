#pragma once
// The paper's vision experiments (Tables 1-4, Figures 4-5) on rendered test sets: 300 test
// images (150 with, 150 without obstacles) from rooms and seeds never used in training, 200
// drawn at random, 10 repeats.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Modules/Perception/VisionLearning/VisionBootstrap.h"

namespace cuefusion::vision {

/// Shared settings of one experiment run; rendered sets are cached for the run.
class ExperimentRun {
 public:
  ExperimentRun(std::uint64_t seed, std::filesystem::path learned_dir,
                std::function<void(const std::string&)> log);

  const std::vector<VisionSample>& training();
  const std::vector<VisionSample>& validation();
  const std::vector<VisionSample>& test();

  /// The learned model of a method from the learned directory (cuefusion::Error if missing).
  std::unique_ptr<Recognizer> loadLearned(Method method, int* threshold);
  /// A fresh MSER-SIFT recogniser for a sigma option and K, trained on the training set, its
  /// threshold tuned on the validation set.
  std::unique_ptr<Recognizer> trainMser(const std::string& sigma_option, double k, int* threshold);
  /// Evidence of a recogniser on a set (progress on the log).
  std::vector<ImageEvidence> evidence(Recognizer& recognizer, const std::vector<VisionSample>& set,
                                      const std::string& what);
  /// Per-image training time: the method trained on each of the first `images` training
  /// images alone (ms per image, mean and std over those images).
  Stat trainingTime(Method method, int images);
  /// The paper's protocol on the test evidence.
  [[nodiscard]] ProtocolResult protocol(const std::vector<ImageEvidence>& evidence,
                                        int threshold) const;

  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  void log(const std::string& line) const {
    if (log_) log_(line);
  }

 private:
  std::uint64_t seed_;
  std::filesystem::path learned_dir_;
  std::function<void(const std::string&)> log_;
  std::optional<std::vector<VisionSample>> training_, validation_, test_;
};

/// The K learned by `learn vision` (vision_tuning.yaml), or 1.3 when there is none.
double learnedK(const std::filesystem::path& learned_dir);

/// Whether the learned MSER-SIFT database used votes from the known places
/// (vision_tuning.yaml mser_sift.known_place_votes; false when absent).
bool learnedKnownPlaces(const std::filesystem::path& learned_dir);

/// The extractor the learned MSER-SIFT database was built with (its MSER regions, sigma option
/// and K), or the defaults with the learned K when there is no database.
features::MserSiftParameters learnedMserSiftParameters(const std::filesystem::path& learned_dir);

/// The FERN configuration of the learned model (its training views included), or
/// the defaults when there is no model.
features::FernParameters learnedFernParameters(const std::filesystem::path& learned_dir);

/// Draws accuracy against threshold (two curves: TP and TN rates, %) as a PNG.
void plotThresholdCurve(const std::vector<Confusion>& by_threshold, int chosen,
                        const std::filesystem::path& png);

}  // namespace cuefusion::vision
