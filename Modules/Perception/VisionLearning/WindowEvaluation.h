#pragma once
// Window-level evaluation on labelled real images (`cuefusion vision eval`): every robot box
// is a positive window, and an equally sized window of the same image that overlaps no robot
// is its negative; a window is classified obstacle when it holds at least `threshold`
// obstacle-labelled features.

#include <vector>

#include "Modules/Perception/VisionLearning/LabelledCsv.h"
#include "Modules/Perception/VisionLearning/VisionMethods.h"

namespace cuefusion::vision {

/// Result of a window evaluation.
struct WindowEvaluation {
  int n_pos = 0;
  int n_neg = 0;
  int true_positives = 0;
  int true_negatives = 0;
  int unplaced_negatives = 0;  ///< robot boxes for which no free window of their size fits
  double test_ms_per_image = 0.0;
  [[nodiscard]] double tpRate() const { return n_pos ? double(true_positives) / n_pos : 0.0; }
  [[nodiscard]] double tnRate() const { return n_neg ? double(true_negatives) / n_neg : 0.0; }
};

/// The negative window for robots[i]: same size, inside the image, overlapping no robot box
/// (scanned deterministically from a position derived from i); empty when none fits.
cv::Rect negativeWindow(const cv::Size& image, const std::vector<cv::Rect>& robots, std::size_t i);

/// Trains MSER-SIFT on the training images (robot boxes as obstacles).
SiftRecognizer trainOnCsv(const std::vector<CsvImage>& images,
                          const features::MserSiftParameters& parameters);

/// Evaluates windows of the test images; threshold <= 0: the database's.
WindowEvaluation evaluateWindows(SiftRecognizer& recognizer, const std::vector<CsvImage>& images,
                                 int threshold);

}  // namespace cuefusion::vision
