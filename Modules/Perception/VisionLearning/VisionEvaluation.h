#pragma once
// Image-level scoring of the recognisers (paper 4.2-4.3): an image with an obstacle is a true
// positive when a group of at least `threshold` obstacle matches lies on a true robot box; an
// image without obstacles is a true negative when no group reaches the threshold. One pass
// per image gives the evidence for every threshold at once.

#include <cstdint>
#include <functional>
#include <vector>

#include "Modules/Perception/Features/DatabaseTraining.h"
#include "Modules/Perception/VisionLearning/VisionDataset.h"
#include "Modules/Perception/VisionLearning/VisionMethods.h"

namespace cuefusion::vision {

/// What a recogniser found in one image, threshold-independent.
struct ImageEvidence {
  bool positive = false;   ///< the image shows an obstacle
  int target_matches = 0;  ///< largest group on a true robot box
  int any_matches = 0;     ///< largest group anywhere
  double test_ms = 0.0;    ///< time to classify the image
};

/// Confusion counts of image-level classification.
struct Confusion {
  int positives = 0;
  int true_positives = 0;
  int negatives = 0;
  int true_negatives = 0;
  [[nodiscard]] double tpRate() const { return positives ? double(true_positives) / positives : 0; }
  [[nodiscard]] double tnRate() const { return negatives ? double(true_negatives) / negatives : 0; }
  /// Balanced accuracy: the mean of the two rates (the sets are balanced in the paper).
  [[nodiscard]] double accuracy() const { return 0.5 * (tpRate() + tnRate()); }
};

/// Mean and (population) standard deviation.
struct Stat {
  double mean = 0.0;
  double std = 0.0;
};
Stat statOf(const std::vector<double>& values);

/// A group lies on a box when at least a quarter of the group box is inside it.
bool groupOnBox(const cv::Rect2d& group, const cv::Rect& box);

/// The camera of a rendered image (its view's head kinematics and joint angles).
ImageCamera cameraOf(const VisionSample& sample);

/// Evidence of one image from its groups.
ImageEvidence evidenceOf(const std::vector<ObstacleGroup>& groups, const VisionSample& sample);

/// Runs the recogniser on every sample with its camera (timed); progress(done, total) after
/// each image.
std::vector<ImageEvidence> collectEvidence(Recognizer& recognizer,
                                           const std::vector<VisionSample>& samples,
                                           const std::function<void(int, int)>& progress = {});

/// The confusion at one threshold over all images, or over the listed ones.
Confusion confusionAt(const std::vector<ImageEvidence>& evidence, int threshold,
                      const std::vector<int>* subset = nullptr);

/// The threshold in [1, max_threshold] with the best balanced accuracy (ties: the smaller).
int bestThreshold(const std::vector<ImageEvidence>& evidence, int max_threshold = 15);

/// `repeats` random subsets of `pick` image indices out of `total` (without replacement).
std::vector<std::vector<int>> drawSubsets(int total, int pick, int repeats, std::uint64_t seed);

/// The image box of a robot's known place: its footprint cylinder (radius_m, `height_m`)
/// projected through the sample's camera, not clipped to the image; zero height when any of
/// it is behind the camera.
cv::Rect2d projectedRobotBox(const VisionSample& sample, const GroundTruthObstacle& robot,
                             double height_m = 0.58);

/// Training images for the features library: every visible robot's box is an obstacle box.
/// With `known_places`, robots cut by the image border or occluded get their whole box from
/// their known place (LabelledImage::full, so their features vote too): the projected box
/// mapped onto the rendered-box convention by the median offsets (centre, bottom) and ratios
/// (height, width) of the whole, uncut robots of these samples.
std::vector<features::LabelledImage> labelledImages(const std::vector<VisionSample>& samples,
                                                    bool known_places = false);

/// Result of the paper's test protocol for one method.
struct ProtocolResult {
  Stat tp_rate;  ///< over the repeats, fractions
  Stat tn_rate;
  Stat test_ms;  ///< per image, over all images of all repeats
  std::vector<Confusion> repeats;
};

/// The paper's protocol: `repeats` random draws of `pick` images, confusion at `threshold`.
ProtocolResult runProtocol(const std::vector<ImageEvidence>& evidence, int threshold, int pick,
                           int repeats, std::uint64_t seed);

}  // namespace cuefusion::vision
