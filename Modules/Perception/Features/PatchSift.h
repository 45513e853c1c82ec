#pragma once
// SIFT orientation and descriptor computed from small patches resampled at the keypoint's
// scale and orientation from a ScaleSpace (Lowe 2004, with OpenCV's constants), so the cost
// per keypoint is constant and no per-call pyramid is built.

#include <vector>

#include "Modules/Perception/Features/ScaleSpace.h"

namespace cuefusion::features {

/// Orientation and descriptor of SIFT keypoints from resampled patches.
class PatchSift {
 public:
  /// samples_per_cell: descriptor samples along each side of one of the 4 x 4 cells.
  explicit PatchSift(int samples_per_cell = 4);

  /// Dominant gradient orientations (radians, image frame: from +x towards +y) at (x, y)
  /// with scale sigma: 36-bin histogram in a 4.5-sigma disc, Gaussian weight 1.5 sigma,
  /// every smoothed peak >= 0.8 of the maximum, parabolically interpolated; at most
  /// max_orientations of them (the strongest first), 0 for no limit.
  void orientations(const ScaleSpace& space, float x, float y, float sigma, int max_orientations,
                    std::vector<float>& out);

  /// 128-d descriptor (4 x 4 cells of 3 sigma, 8 bins, trilinear interpolation, Gaussian
  /// weight of 2 cells, normalised, clipped at 0.2, renormalised, scaled by 512 and
  /// saturated to 0..255 like OpenCV's SIFT) written to out[0..127].
  void describe(const ScaleSpace& space, float x, float y, float sigma, float angle_rad,
                float* out);

  [[nodiscard]] int samplesPerCell() const { return samples_per_cell_; }

 private:
  int samples_per_cell_;
  // Orientation disc: offsets in samples, Gaussian weights.
  std::vector<float> ori_u_, ori_v_, ori_w_;
  // Descriptor grid (without its one-sample border): offsets in samples, bin coordinates,
  // Gaussian weights.
  std::vector<float> des_rbin_, des_cbin_, des_w_;
  std::vector<float> grid_, gx_, gy_, angle_, magnitude_;
};

}  // namespace cuefusion::features
