#pragma once
// Colour constancy for the colour map (von Kries's diagonal model): the learned table knows
// the SPL colours under the lighting it was learned for, and a dimmer or tinted light moves
// every colour out of its cells (a white NAO at gain 0.8 falls in its background cells). The
// field carpet is the one colour every on-field image shows in quantity, so its mean against
// its known colour gives one factor per channel that maps the image back to that lighting.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "Modules/Perception/Color/ColorTable.h"

namespace cuefusion {

/// How the per-channel correction is estimated from the field's colour.
struct IlluminationCorrectionParameters {
  bool enabled = true;
  /// Mean (B, G, R) of the field carpet's pixels under the lighting the table was learned
  /// for (Sim2D's carpet at gain 1: docs/vision.md, "Lighting").
  std::vector<double> reference_field_bgr{49.3, 140.1, 59.4};
  int sample_step_px = 4;            ///< every Nth pixel of every Nth row is sampled
  double min_field_fraction = 0.05;  ///< fewer sampled field pixels: no estimate
  int iterations = 3;                ///< relabel-and-rescale passes (converges in 2-3)
  /// Corrections nearer 1 than this in every channel are not applied: the table was learned
  /// over that range of lighting, and under the learned light the estimate itself varies by
  /// up to 12 % with the patch of carpet in view (docs/vision.md, "Lighting").
  double min_correction = 0.15;
  double max_correction = 2.0;  ///< factors are clamped to [1 / this, this]
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("reference_field_bgr", reference_field_bgr);
    v("sample_step_px", sample_step_px);
    v("min_field_fraction", min_field_fraction);
    v("iterations", iterations);
    v("min_correction", min_correction);
    v("max_correction", max_correction);
  }
};

/// Why these parameters cannot work (empty when they can).
std::string illuminationParameterProblem(const IlluminationCorrectionParameters& parameters);

/// The estimate of one image.
struct IlluminationEstimate {
  bool field_seen = false;               ///< enough field pixels for an estimate
  double field_fraction = 0.0;           ///< of the sampled pixels, at the last pass
  cv::Vec3d factors_bgr{1.0, 1.0, 1.0};  ///< estimated per-channel correction
  bool applied = false;                  ///< the factors leave the learned range
};

/// Estimates the per-channel factors that bring the field in a CV_8UC3 BGR image to its
/// reference colour, relabelling the sampled pixels through the table after each rescale.
/// Expects parameters without a problem (illuminationParameterProblem).
IlluminationEstimate estimateIllumination(const IlluminationCorrectionParameters& parameters,
                                          const ColorTable& table, const cv::Mat& bgr);

/// Multiplies each channel by its factor (saturating) into `out`.
void applyIllumination(const cv::Mat& bgr, const cv::Vec3d& factors_bgr, cv::Mat& out);

}  // namespace cuefusion
