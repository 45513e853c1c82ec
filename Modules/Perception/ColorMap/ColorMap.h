#pragma once
#include <string>

#include "Framework/Module.h"
#include "Modules/Perception/Color/ColorSegmenter.h"
#include "Modules/Perception/Color/ColorTable.h"
#include "Modules/Perception/Color/IlluminationCorrection.h"
#include "Modules/Perception/Color/RobotColorDetector.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/ColorObstaclePercept.h"
#include "Representations/Perception/ColorSegmentation.h"

namespace cuefusion {

/// Parameters of ColorMap.
struct ColorMapParameters {
  std::string table_file = "color_map.bin";  ///< in Config/Learned/
  int min_region_pixels = 8;
  IlluminationCorrectionParameters illumination;
  RobotColorDetectorParameters detector;
  template <class V>
  void visit(V& v) {
    v("table_file", table_file);
    v("min_region_pixels", min_region_pixels);
    v("illumination", illumination);
    v("detector", detector);
  }
};

/// Scheme VC: corrects the image's colours for the lighting (from the field's colour), segments
/// it through the learned colour map into runs and regions and finds robots from their red or
/// blue part patterns.
class ColorMap : public Module<ColorMapParameters> {
 public:
  Requires<CameraImage> image{this};
  Requires<CameraInfo> camera_info{this};
  Requires<CameraMatrix> camera_matrix{this};
  Provides<ColorSegmentation> segmentation{this};
  Provides<ColorObstaclePercept> percept{this};

  /// Loads Learned/<table_file>; throws cuefusion::Error naming the file when it is unusable
  /// or the illumination parameters cannot work.
  void start(const ModuleContext& context) override;
  void update(ColorSegmentation& out);
  void update(ColorObstaclePercept& out);

  /// Uses this table instead of the learned file (tests, tools).
  void setTable(ColorTable table) { table_ = std::move(table); }
  /// Frames without a usable image (empty, wrong type, wrong size) since start-up.
  [[nodiscard]] long badImages() const { return bad_images_; }
  /// Frames whose camera matrix was invalid (no distances) since start-up.
  [[nodiscard]] long invalidCameraMatrices() const { return invalid_matrices_; }
  /// Robot candidates dropped because their box does not fit one robot at its distance.
  [[nodiscard]] long implausibleRobots() const { return implausible_robots_; }
  /// Frames whose colours were corrected for the lighting before the lookup.
  [[nodiscard]] long illuminationCorrectedFrames() const { return corrected_frames_; }
  /// Frames with too little recognisable field to estimate the lighting (looked up as they are).
  [[nodiscard]] long framesWithoutFieldForIllumination() const { return fieldless_frames_; }

 private:
  void segment();
  ColorTable table_;
  ColorSegmentation work_;
  bool fresh_ = false;  ///< work_ holds this cycle's segmentation
  long bad_images_ = 0;
  long invalid_matrices_ = 0;
  long implausible_robots_ = 0;
  long corrected_frames_ = 0;
  long fieldless_frames_ = 0;
  cv::Mat corrected_;  ///< scratch: the image after the illumination correction
};

}  // namespace cuefusion
