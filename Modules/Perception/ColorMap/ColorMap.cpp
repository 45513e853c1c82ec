#include "Modules/Perception/ColorMap/ColorMap.h"

#include <string>

#include "Framework/Error.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void ColorMap::start(const ModuleContext& context) {
  if (const std::string problem = illuminationParameterProblem(params.illumination);
      !problem.empty())
    throw Error("ColorMap illumination." + problem);
  table_ = ColorTable::load(context.paths.learned(params.table_file));
}

void ColorMap::segment() {
  work_ = ColorSegmentation{};
  const cv::Mat& bgr = image->bgr;
  if (bgr.empty() || bgr.type() != CV_8UC3 || bgr.cols != camera_info->width_px ||
      bgr.rows != camera_info->height_px) {
    ++bad_images_;
    return;
  }
  const IlluminationEstimate light = estimateIllumination(params.illumination, table_, bgr);
  work_.illumination_factors_bgr = light.factors_bgr;
  work_.illumination_corrected = light.applied;
  if (params.illumination.enabled && !light.field_seen) ++fieldless_frames_;
  // A fresh label buffer each cycle: last cycle's segmentation may still share the old one.
  if (light.applied) {
    ++corrected_frames_;
    applyIllumination(bgr, light.factors_bgr, corrected_);
    table_.classifyBgr(corrected_, work_.labels);
  } else {
    table_.classifyBgr(bgr, work_.labels);
  }
  ColorSegmenterParameters segmenter;
  segmenter.min_region_pixels = params.min_region_pixels;
  segmentLabels(segmenter, work_);
  work_.valid = true;
}

void ColorMap::update(ColorSegmentation& out) {
  segment();
  fresh_ = true;
  out = work_;
}

void ColorMap::update(ColorObstaclePercept& out) {
  if (!fresh_) segment();  // the segmentation output is switched off: segment here
  fresh_ = false;
  if (!work_.valid) return;
  if (!camera_matrix->valid) {
    ++invalid_matrices_;
    return;
  }
  out.obstacles = detectColorRobots(params.detector, work_, camera_matrix->camera_to_robot,
                                    *camera_info, &implausible_robots_);
  out.image_processed = true;
}

CUEFUSION_MODULE(ColorMap, "Perception")

}  // namespace cuefusion
