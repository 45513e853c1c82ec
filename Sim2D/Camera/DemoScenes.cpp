#include "Sim2D/Camera/DemoScenes.h"

#include <cmath>
#include <numbers>
#include <random>

namespace cuefusion::sim2d {

RenderScene demoMatchScene(std::uint64_t seed) {
  RenderScene scene;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> jitter(0.0, 0.25);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  // Field players of both teams spread over the field; robot 0 near its own penalty area.
  const double positions[10][2] = {{-3.2, 0.0}, {-1.2, 1.0}, {-0.8, -1.3}, {0.9, 0.3}, {-4.3, 0.1},
                                   {1.6, -0.4}, {0.6, 1.5},  {1.3, -1.8},  {2.8, 0.9}, {4.3, 0.0}};
  for (int i = 0; i < 10; ++i) {
    RenderRobot robot;
    robot.id = i;
    robot.team = i < 5 ? TeamColor::red : TeamColor::blue;
    robot.pose.translation_m = {positions[i][0] + jitter(rng), positions[i][1] + jitter(rng)};
    robot.pose.rotation_rad = heading(rng);
    scene.robots.push_back(robot);
  }
  scene.robots[0].pose = {{-3.2, 0.0}, 0.0};
  scene.ball = RenderBall{{-1.8 + jitter(rng), 0.3 + jitter(rng)}, 0.05};
  scene.background_seed = seed;
  return scene;
}

RenderScene demoOfficeScene(std::uint64_t seed) {
  RenderScene scene;
  scene.draw_field = false;
  scene.background_style = 1;
  scene.background_seed = seed;
  scene.field.length_m = 6.0;
  scene.field.width_m = 4.0;
  scene.room_margin_m = 1.0;
  scene.lighting.gain = 0.9;
  scene.lighting.color_cast = {0.95, 1.0, 1.08};  // warm office light
  const cv::Vec3b desk_colors[] = {{70, 110, 150}, {200, 200, 195}, {60, 60, 65}};
  const double desks[3][3] = {{1.8, 1.2, 0.2}, {2.2, -1.0, 1.4}, {-0.5, 2.0, 0.0}};
  for (int i = 0; i < 3; ++i) {
    RenderBox box;
    box.id = 100 + i;
    box.pose = {{desks[i][0], desks[i][1]}, desks[i][2]};
    box.size_m = {1.2, 0.7};
    box.height_m = 0.75;
    box.color_bgr = desk_colors[i];
    scene.boxes.push_back(box);
  }
  const double robots[4][3] = {
      {-2.0, 0.0, 0.0}, {0.6, 0.4, 2.5}, {1.2, -0.5, 0.9}, {-0.4, -1.2, -1.6}};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> jitter(0.0, 0.1);
  for (int i = 0; i < 4; ++i) {
    RenderRobot robot;
    robot.id = i;
    robot.team = i % 2 ? TeamColor::blue : TeamColor::red;
    robot.pose = {{robots[i][0] + (i ? jitter(rng) : 0.0), robots[i][1] + (i ? jitter(rng) : 0.0)},
                  robots[i][2]};
    scene.robots.push_back(robot);
  }
  return scene;
}

CameraView demoView(const RenderScene& scene, int robot_id, double head_yaw_rad,
                    double head_pitch_rad, int width_px, int height_px) {
  CameraView view;
  view.robot_id = robot_id;
  for (const RenderRobot& robot : scene.robots) {
    if (robot.id == robot_id) view.robot_pose = robot.pose;
  }
  view.head_yaw_rad = head_yaw_rad;
  view.head_pitch_rad = head_pitch_rad;
  view.info = makeCameraInfo(width_px, height_px, 58.0 * std::numbers::pi / 180.0);
  return view;
}

}  // namespace cuefusion::sim2d
