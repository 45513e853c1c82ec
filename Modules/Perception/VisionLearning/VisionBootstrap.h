#pragma once
// Bootstrap learning of the vision schemes (paper 4.1-4.2): render training (30 + 30) and
// validation (50 + 50) images in Sim2D, learn the colour map from the class masks, build the
// MSER-SIFT database for each sigma option and K, tune option, K and the match threshold on
// the validation set, train the DoG-SIFT and FERN baselines the same way, and write
// Config/Learned/.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "Modules/Perception/Color/ColorTableLearner.h"
#include "Modules/Perception/VisionLearning/VisionEvaluation.h"
#include "Modules/Perception/VisionLearning/VisionTuning.h"

namespace cuefusion::vision {

/// The paper's image sets, each from its own seeds and rooms.
DatasetSpec trainingSpec(std::uint64_t seed);    ///< 30 + 30, with class masks
DatasetSpec validationSpec(std::uint64_t seed);  ///< 50 + 50, with class masks
DatasetSpec testSpec(std::uint64_t seed);        ///< 150 + 150, rooms never used above

/// OpenCV SIFT with at most 200 keypoints per image (the baseline's learned configuration).
features::DogSiftParameters cappedDogParameters();

/// Options of the bootstrap.
struct BootstrapOptions {
  std::uint64_t seed = 1;
  std::vector<double> k_grid{1.0, 1.15, 1.3, 1.45, 1.6};  ///< K values for sigma = K sqrt(.)
  int max_threshold = 15;
  SiftTuningGrid sift_grid;  ///< match rules tried with every threshold (MSER-SIFT and SIFT)
  /// Databases tried without and with votes from the robots' known places (labelledImages);
  /// the validation set chooses, for MSER-SIFT and SIFT alike.
  std::vector<bool> known_place_votes{false, true};
  /// MSER-SIFT's regions tried (delta, smallest area; the rest as MserParameters): the
  /// features library's default first, then denser ones; the validation set chooses.
  std::vector<std::pair<int, int>> mser_delta_min_area{{5, 60}, {4, 30}, {3, 30}};
  bool train_fern = true;
  ColorTableLearningParameters color;
  features::DatabaseTrainingParameters database;
  /// FERN's parameters apart from its random affine views per training keypoint.
  features::FernParameters fern;
  /// FERN's views per training keypoint (training cost grows with them): the reference
  /// implementation's count by default; with several, the validation set chooses, the fewer
  /// views on a tie (`--fern-views` for sensitivity sweeps).
  std::vector<int> fern_views{features::FernParameters{}.training_views};
  /// DoG-SIFT baseline: the strongest 200 keypoints per image keep its database under 2 MB.
  features::DogSiftParameters dog = cappedDogParameters();
  std::function<void(const std::string&)> log;  ///< progress lines (may be empty)
};

/// One tuned configuration and how it did on the validation set.
struct TunedCandidate {
  std::string method;        ///< mser_sift, sift, fern
  std::string sigma_option;  ///< mser_sift only
  double k = 0.0;            ///< mser_sift k_sqrt only
  int threshold = 0;
  Confusion validation;
  int database_size = 0;         ///< descriptors kept (0 for fern)
  features::MatchRule rule;      ///< mser_sift, sift: tuned with the threshold
  double decision_log_odds = 0;  ///< fern: tuned with the threshold
  bool known_places = false;     ///< mser_sift, sift: votes from the known places too
  int mser_delta = 0;            ///< mser_sift: MSER delta and smallest region (pixels)
  int mser_min_area = 0;
  int fern_views = 0;  ///< fern: random affine views per training keypoint
};

/// Everything the bootstrap chose and wrote.
struct BootstrapResult {
  std::vector<TunedCandidate> mser_candidates;  ///< every option/K tried
  TunedCandidate mser_sift;                     ///< the chosen one
  TunedCandidate sift;
  std::vector<TunedCandidate> fern_candidates;  ///< every view count tried
  TunedCandidate fern;                          ///< the chosen one
  int color_cells = 0;
  double color_pixel_accuracy = 0.0;  ///< validation pixels labelled as their mask says
  std::vector<std::string> files;     ///< written, relative to the learned directory
};

/// Runs the bootstrap and writes the learned files into `learned_dir`.
BootstrapResult runBootstrap(const BootstrapOptions& options,
                             const std::filesystem::path& learned_dir);

/// The MSER-SIFT parameters for an option, K and MSER regions (the rest as in the features
/// library).
features::MserSiftParameters mserParameters(const std::string& sigma_option, double k,
                                            const features::MserParameters& mser = {});

}  // namespace cuefusion::vision
