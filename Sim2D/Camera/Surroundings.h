#pragma once
// The room around the field: carpet, floor, ceiling and four textured walls, generated
// procedurally from the scene's background style and seed (a sports hall or an office).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "Sim2D/Camera/RenderScene.h"
#include "Sim2D/Camera/Texture.h"

namespace cuefusion::sim2d {

/// Room geometry and textures; walls in the order +x, -x, +y, -y.
struct Surroundings {
  bool has_carpet = true;
  Eigen::Vector2d carpet_half_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d room_half_m = Eigen::Vector2d::Zero();
  double wall_height_m = 3.5;
  Texture carpet;                ///< tiled, field frame
  Texture floor;                 ///< tiled, outside the carpet
  Texture ceiling;               ///< tiled
  std::array<Texture, 4> walls;  ///< not tiled; column 0 at the left end seen from inside

  /// True if this was built for the same room as `scene` would give.
  [[nodiscard]] bool matches(const RenderScene& scene) const;

  /// Generates everything (deterministic for style and seed; tens of milliseconds).
  static Surroundings generate(const RenderScene& scene);

 private:
  int style_ = 0;
  std::uint64_t seed_ = 0;
  bool draw_field_ = true;
  double margin_m_ = 0.0;
  Eigen::Vector2d field_half_m_ = Eigen::Vector2d::Zero();
  double border_m_ = 0.0;
};

}  // namespace cuefusion::sim2d
