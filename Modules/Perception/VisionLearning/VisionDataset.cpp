#include "Modules/Perception/VisionLearning/VisionDataset.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "Framework/Math/CameraGeometry.h"
#include "Sim2D/Camera/CameraRenderer.h"

namespace cuefusion::vision {
namespace {

using sim2d::CameraView;
using sim2d::RenderScene;

std::uint64_t mix(std::uint64_t x) {  // splitmix64: independent streams from nearby seeds
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A room: hall with an SPL field, or an office without one; lighting varies per room.
RenderScene makeRoom(std::uint64_t room_seed) {
  std::mt19937_64 rng(room_seed);
  RenderScene scene;
  scene.background_seed = room_seed;
  const bool office = uniform(rng, 0, 1) < 0.3;
  if (office) {
    scene.draw_field = false;
    scene.background_style = 1;
    scene.field.length_m = 6.0;
    scene.field.width_m = 4.0;
    scene.room_margin_m = 1.0;
  }
  scene.lighting.gain = uniform(rng, 0.8, 1.15);
  scene.lighting.color_cast = {uniform(rng, 0.93, 1.07), uniform(rng, 0.95, 1.05),
                               uniform(rng, 0.93, 1.07)};
  scene.lighting.noise_sigma = uniform(rng, 1.5, 5.0);
  scene.lighting.blur_sigma_px = uniform(rng, 0.0, 0.8);
  return scene;
}

/// Desks and boxes for office rooms (negatives with obstacles that are not robots).
void addFurniture(RenderScene& scene, std::mt19937_64& rng) {
  if (scene.draw_field) return;
  const cv::Vec3b colors[] = {{70, 110, 150}, {200, 200, 195}, {60, 60, 65}, {40, 80, 120}};
  const int n = 2 + static_cast<int>(uniform(rng, 0, 3));
  for (int i = 0; i < n; ++i) {
    sim2d::RenderBox box;
    box.id = 100 + i;
    box.pose = {{uniform(rng, -2.5, 2.5), uniform(rng, -1.7, 1.7)}, uniform(rng, -1.6, 1.6)};
    box.size_m = {uniform(rng, 0.5, 1.4), uniform(rng, 0.4, 0.8)};
    box.height_m = uniform(rng, 0.4, 0.8);
    box.color_bgr = colors[static_cast<std::size_t>(uniform(rng, 0, 4)) % 4];
    scene.boxes.push_back(box);
  }
}

/// The camera robot somewhere inside the room, looking in some direction.
CameraView makeView(const RenderScene& scene, const DatasetSpec& spec, std::mt19937_64& rng) {
  CameraView view;
  view.robot_id = 0;
  const double hx = 0.5 * scene.field.length_m - 0.5;
  const double hy = 0.5 * scene.field.width_m - 0.5;
  view.robot_pose = {{uniform(rng, -hx, hx), uniform(rng, -hy, hy)},
                     uniform(rng, -std::numbers::pi, std::numbers::pi)};
  view.head_yaw_rad = uniform(rng, -0.6, 0.6);
  view.head_pitch_rad = uniform(rng, 0.0, 0.4);
  view.info = makeCameraInfo(spec.width_px, spec.height_px, 58.0 * std::numbers::pi / 180.0);
  return view;
}

/// Places `count` robots: in view (positives) or behind the camera (negatives).
void placeRobots(RenderScene& scene, const CameraView& view, const DatasetSpec& spec, bool in_view,
                 std::mt19937_64& rng) {
  scene.robots.clear();
  sim2d::RenderRobot self;
  self.id = 0;
  self.pose = view.robot_pose;
  scene.robots.push_back(self);
  const double gaze = view.robot_pose.rotation_rad + view.head_yaw_rad;
  const double half_fov = 0.5 * view.info.horizontal_fov_rad;
  const int count =
      in_view ? 1 + static_cast<int>(uniform(rng, 0, 2.2)) : static_cast<int>(uniform(rng, 0, 3.5));
  for (int i = 0; i < count; ++i) {
    sim2d::RenderRobot robot;
    robot.id = i + 1;
    robot.team = uniform(rng, 0, 1) < 0.5 ? sim2d::TeamColor::red : sim2d::TeamColor::blue;
    const double distance = uniform(rng, spec.min_distance_m, spec.max_distance_m);
    // Negatives: behind the camera, outside its field of view.
    const double bearing = in_view ? gaze + uniform(rng, -0.85, 0.85) * half_fov
                                   : gaze + std::numbers::pi + uniform(rng, -1.2, 1.2);
    robot.pose.translation_m = view.robot_pose.translation_m +
                               distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    robot.pose.rotation_rad = uniform(rng, -std::numbers::pi, std::numbers::pi);
    scene.robots.push_back(robot);
  }
  scene.ball.reset();
  if (scene.draw_field && uniform(rng, 0, 1) < 0.4) {
    const double d = uniform(rng, 0.5, 3.0);
    const double b = gaze + uniform(rng, -0.6, 0.6);
    scene.ball = sim2d::RenderBall{
        view.robot_pose.translation_m + d * Eigen::Vector2d(std::cos(b), std::sin(b)), 0.05};
  }
}

}  // namespace

std::vector<VisionSample> renderDataset(const DatasetSpec& spec,
                                        const std::function<void(int, int)>& progress) {
  std::vector<VisionSample> samples;
  const int total = spec.with_obstacles + spec.without_obstacles;
  samples.reserve(static_cast<std::size_t>(total));
  std::unique_ptr<sim2d::CameraRenderer> renderer;
  RenderScene room;
  int room_index = -1;
  for (int i = 0; i < total; ++i) {
    const bool positive = i < spec.with_obstacles;
    const int room_of_image = i / std::max(1, spec.images_per_room);
    if (room_of_image != room_index) {
      room_index = room_of_image;
      room = makeRoom(mix(mix(spec.seed) ^ mix(static_cast<std::uint64_t>(room_index) + 1)));
      std::mt19937_64 furniture_rng(mix(room.background_seed));
      addFurniture(room, furniture_rng);
      renderer = std::make_unique<sim2d::CameraRenderer>(room);
    }
    std::mt19937_64 rng(mix(mix(spec.seed + 0x5151) ^ mix(static_cast<std::uint64_t>(i) + 1)));
    // Redraw until the image is what it should be: a visible robot, or none at all.
    for (int attempt = 0;; ++attempt) {
      const CameraView view = makeView(room, spec, rng);
      RenderScene scene = room;
      placeRobots(scene, view, spec, positive, rng);
      sim2d::RenderedFrame frame = renderer->render(scene, view, spec.masks, rng());
      VisionSample sample;
      sample.view = view;
      sample.room = room_index;
      for (const GroundTruthObstacle& o : frame.visible) {
        if (!o.is_robot || !o.in_view) continue;
        const cv::Rect box(o.box_x_px, o.box_y_px, o.box_width_px, o.box_height_px);
        sample.robot_boxes.push_back(box);
        sample.robots.push_back(o);
        if (o.visible_fraction >= spec.min_visible_fraction &&
            o.box_height_px >= spec.min_box_height_px) {
          sample.target_boxes.push_back(box);
          sample.target_distances_m.push_back(o.distance_m);
        }
      }
      sample.has_obstacle = !sample.target_boxes.empty();
      const bool wanted = positive ? sample.has_obstacle : sample.robot_boxes.empty();
      if (!wanted && attempt < 50) continue;
      sample.bgr = frame.bgr;
      sample.class_mask = frame.class_mask;
      samples.push_back(std::move(sample));
      break;
    }
    if (progress) progress(i + 1, total);
  }
  return samples;
}

}  // namespace cuefusion::vision
