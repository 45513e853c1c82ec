#pragma once
// Fixed example scenes for the renderer's benchmark, tests and documentation images (the
// simulator builds its own scenes from scenario files).

#include <cstdint>

#include "Sim2D/Camera/RenderScene.h"

namespace cuefusion::sim2d {

/// Ten robots (five red, five blue) in match-like positions, seeded jitter, a ball, a hall.
RenderScene demoMatchScene(std::uint64_t seed);

/// A room without field markings: desks and four robots (office style).
RenderScene demoOfficeScene(std::uint64_t seed);

/// The camera of robot `robot_id` of a scene, looking with the given head angles.
CameraView demoView(const RenderScene& scene, int robot_id, double head_yaw_rad,
                    double head_pitch_rad, int width_px = 640, int height_px = 480);

}  // namespace cuefusion::sim2d
