#pragma once
// Linear-time MSER (Nistér & Stewénius 2008): the component tree is built by flood filling
// with a boundary heap of 256 grey-level buckets; every tree node keeps its region's moments
// (count, sums of x, y, xx, xy, yy), so regions come out as ellipses without pixel lists.

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace cuefusion::features {

/// Parameters of the MSER detector (names as in cv::MSER where they mean the same).
struct MserParameters {
  int delta = 5;                ///< grey-level step of the stability test
  int min_area = 60;            ///< pixels
  int max_area = 14400;         ///< pixels
  double max_variation = 0.25;  ///< (|Q(g+delta)| - |Q(g-delta)|) / |Q(g)|
  double min_diversity = 0.2;   ///< nested regions closer in area than this are one region
  bool dark_on_bright = true;   ///< regions darker than their surroundings
  bool bright_on_dark = true;   ///< regions brighter than their surroundings (inverted image)
  template <class V>
  void visit(V& v) {
    v("delta", delta);
    v("min_area", min_area);
    v("max_area", max_area);
    v("max_variation", max_variation);
    v("min_diversity", min_diversity);
    v("dark_on_bright", dark_on_bright);
    v("bright_on_dark", bright_on_dark);
  }
};

/// One maximally stable region as an ellipse from its second moments (1-sigma semi-axes).
struct MserRegion {
  double x = 0.0;  ///< centroid, pixels
  double y = 0.0;
  double a = 0.0;    ///< major 1-sigma semi-axis, pixels (sqrt of the larger eigenvalue)
  double b = 0.0;    ///< minor 1-sigma semi-axis
  double c = 0.0;    ///< orientation of the major axis, radians from +x towards +y (image)
  double cxx = 0.0;  ///< covariance of the pixel coordinates
  double cxy = 0.0;
  double cyy = 0.0;
  int area = 0;          ///< pixels
  int level = 0;         ///< grey level of the region's threshold (inverted image: 255 - level)
  double variation = 0;  ///< the stability score that selected it
  bool bright = false;   ///< found on the inverted image (brighter than its surroundings)
};

/// Ellipse (a, b, c) of a region from its pixel-coordinate covariance.
void ellipseFromCovariance(MserRegion& region);

/// Reusable MSER detector: keeps its buffers between frames (one per robot, not shared).
class MserDetector {
 public:
  explicit MserDetector(MserParameters parameters = {}) : params_(parameters) {}
  /// Regions of an 8-bit grey image (CV_8UC1); other types give no regions.
  std::vector<MserRegion> detect(const cv::Mat& grey);
  [[nodiscard]] const MserParameters& parameters() const { return params_; }

 private:
  /// A node of the component tree: one extremal region at one grey level.
  struct Node {
    std::int64_t n, sx, sy, sxx, sxy, syy;
    int level;
    int parent;       ///< -1: root
    int first_child;  ///< -1: leaf
    int next_sibling;
    int largest_child;
  };
  /// A component under construction on the flood-fill stack.
  struct Component {
    std::int64_t n, sx, sy, sxx, sxy, syy;
    int level;
    int first_child;  ///< nodes merged into it (linked by next_sibling)
    int largest_child;
  };

  void buildTree();
  void emit(Component& component);
  void selectRegions(bool bright, std::vector<MserRegion>& out);

  MserParameters params_;
  int width_ = 0;
  int height_ = 0;
  int shift_ = 0;                     ///< padded row stride is 1 << shift_
  std::vector<std::uint8_t> grey_;    ///< padded image (possibly inverted)
  std::vector<std::uint16_t> cells_;  ///< grey | state << 8 (0 unseen, 1..4 next edge + 1, 5 done)
  std::vector<std::int32_t> heap_;    ///< boundary pixels, bucketed by grey level
  std::vector<Node> nodes_;
  std::vector<Component> stack_;
  std::vector<float> variation_;
  std::vector<std::uint8_t> selected_;
};

}  // namespace cuefusion::features
