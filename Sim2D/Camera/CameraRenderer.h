#pragma once
// Renders a NAO camera frame of a RenderScene with its ground truth: the room and carpet per
// pixel (BackgroundRaster), then field lines, barriers, and goals, ball, boxes and robots as
// flat-shaded convex polygons painted far to near (painter's algorithm), then the sensor
// (lighting, blur, noise). Visible boxes and fractions come from a per-pixel object mask.

#include <cstdint>
#include <vector>

#include "Sim2D/Camera/CameraProjector.h"
#include "Sim2D/Camera/FieldGeometry.h"
#include "Sim2D/Camera/RenderScene.h"
#include "Sim2D/Camera/SensorEffects.h"
#include "Sim2D/Camera/Surroundings.h"
#include "Sim2D/Camera/VisibleObstacles.h"

namespace cuefusion::sim2d {

/// A camera renderer for one world. Not thread-safe (it reuses scratch buffers); use one per
/// thread. Cheap to call for many views of the same scene.
class CameraRenderer {
 public:
  /// Generates the surroundings' textures for the scene's room, style and background seed.
  explicit CameraRenderer(const RenderScene& scene);

  /// One frame of `scene` seen from `view`; masks only when asked; the noise follows
  /// frame_seed. Throws std::invalid_argument for an unusable view (size, focal length) or
  /// duplicate obstacle ids. A scene with a different room than the constructor's is
  /// rendered correctly after regenerating the textures (counted in roomRebuilds()).
  RenderedFrame render(const RenderScene& scene, const CameraView& view, bool with_masks,
                       std::uint64_t frame_seed);

  /// How often the surroundings had to be regenerated for a changed room.
  [[nodiscard]] int roomRebuilds() const { return room_rebuilds_; }

  /// The generated room (for top-down drawings and tests).
  [[nodiscard]] const Surroundings& surroundings() const { return room_; }

 private:
  void prepareField(const FieldDimensions& field);

  Surroundings room_;
  SensorEffects sensor_;
  std::vector<double> field_key_;
  std::vector<GroundPolygon> lines_;
  std::vector<GoalGeometry> goals_;
  std::vector<Face> barriers_;
  int room_rebuilds_ = 0;
  cv::Mat slots_;        ///< scratch: obstacle slot per pixel
  CoverageMeter meter_;  ///< scratch: footprint canvases
};

}  // namespace cuefusion::sim2d
