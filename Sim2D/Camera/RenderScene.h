#pragma once
// The contract between the Sim2D world and its camera renderer: what is in the world this
// instant (RenderScene), from where it is seen (CameraView), and what comes out.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "Framework/Math/CameraGeometry.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Pose2D.h"
#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/FieldDimensions.h"

namespace cuefusion::sim2d {

/// Team colour of a robot's parts (the paper's red or blue markers).
enum class TeamColor { red, blue };

/// An upright NAO-like figure standing on the ground.
struct RenderRobot {
  int id = 0;
  Pose2D pose;  ///< field frame; rotation is the direction it faces
  TeamColor team = TeamColor::red;
  double height_m = 0.58;
};

/// A static box-shaped obstacle (desk, cabinet, box) standing on the ground.
struct RenderBox {
  int id = 0;
  Pose2D pose;  ///< centre, field frame
  Eigen::Vector2d size_m{0.8, 0.6};
  double height_m = 0.75;
  cv::Vec3b color_bgr{90, 110, 140};
};

/// The ball.
struct RenderBall {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double radius_m = 0.05;
};

/// Scene lighting and camera sensor effects.
struct Lighting {
  double gain = 1.0;                    ///< overall brightness factor
  cv::Vec3d color_cast{1.0, 1.0, 1.0};  ///< per-channel (B, G, R) factors
  double noise_sigma = 3.0;             ///< Gaussian pixel noise, grey levels
  double blur_sigma_px = 0.0;           ///< optical blur before the noise (0: none)
};

/// Everything visible in the world at one instant.
struct RenderScene {
  FieldDimensions field;
  std::vector<RenderRobot> robots;
  std::vector<RenderBox> boxes;
  std::optional<RenderBall> ball;
  Lighting lighting;
  int background_style = 0;  ///< 0: sports hall, 1: office (which textures surround the field)
  std::uint64_t background_seed = 1;  ///< fixes the surroundings' random content per scenario
  bool draw_field = true;      ///< false: a plain room floor without carpet, lines, goals, barriers
  double room_margin_m = 2.0;  ///< walls this far outside the carpet (or the field if no carpet)
  double wall_height_m = 3.5;  ///< room walls; the ceiling is above them
};

/// Where the camera is and what it is.
struct CameraView {
  int robot_id = -1;  ///< the viewing robot (never drawn in its own image)
  Pose2D robot_pose;  ///< field frame
  double head_yaw_rad = 0.0;
  double head_pitch_rad = 0.35;
  HeadKinematics kinematics;
  CameraInfo info;  ///< from makeCameraInfo
};

/// One rendered frame and its ground truth.
struct RenderedFrame {
  cv::Mat bgr;  ///< CV_8UC3
  std::vector<GroundTruthObstacle>
      visible;              ///< obstacles with any visible pixel (boxes and robots)
  cv::Mat class_mask;       ///< CV_8U ColorClass per pixel (on request)
  cv::Mat id_mask;          ///< CV_32S object id per pixel, -1 none (on request)
  int skipped_objects = 0;  ///< robots, boxes or a ball left out (non-finite pose or size, or
                            ///< beyond 32000 obstacles)
};

}  // namespace cuefusion::sim2d
