#include "Sim2D/Camera/CameraRenderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "Framework/Math/Pose2DMath.h"
#include "Sim2D/Camera/BackgroundRaster.h"
#include "Sim2D/Camera/FramePainter.h"
#include "Sim2D/Camera/RobotFigure.h"
#include "Sim2D/Camera/VisibleObstacles.h"

namespace cuefusion::sim2d {

namespace {

constexpr std::size_t kMaxObstacles = 32000;
const cv::Vec3f kLineWhite(236, 240, 240);
const cv::Vec3f kNet(205, 205, 200);
const cv::Vec3f kBallOrange(20, 110, 245);

std::vector<double> fieldKey(FieldDimensions field) {
  std::vector<double> key;
  auto collect = [&key](const char*, double& value) { key.push_back(value); };
  field.visit(collect);
  return key;
}

bool finite(const Pose2D& pose) {
  return std::isfinite(pose.translation_m.x()) && std::isfinite(pose.translation_m.y()) &&
         std::isfinite(pose.rotation_rad);
}

void checkView(const CameraView& view) {
  const CameraInfo& info = view.info;
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("CameraRenderer: unusable CameraView: " + what);
  };
  if (info.width_px < 8 || info.width_px > 4096 || info.height_px < 8 || info.height_px > 4096) {
    fail("image size " + std::to_string(info.width_px) + "x" + std::to_string(info.height_px) +
         " outside 8..4096 (use makeCameraInfo)");
  }
  if (!(info.fx_px > 0) || !(info.fy_px > 0) || !std::isfinite(info.fx_px) ||
      !std::isfinite(info.fy_px) || !std::isfinite(info.cx_px) || !std::isfinite(info.cy_px)) {
    fail("focal length / principal point not set (fx_px=" + std::to_string(info.fx_px) +
         "; use makeCameraInfo)");
  }
  if (!finite(view.robot_pose) || !std::isfinite(view.head_yaw_rad) ||
      !std::isfinite(view.head_pitch_rad)) {
    fail("non-finite robot pose or head angles");
  }
}

/// One thing to paint, ordered by its distance from the camera (painted far to near).
struct DrawItem {
  enum class Kind { solids, net, ball } kind = Kind::solids;
  double depth_m = 0.0;
  std::size_t begin = 0;  ///< solids: range in the frame's solid list; net: goal index
  std::size_t end = 0;
  int slot = -1;  ///< obstacle slot, -1 for goals and ball
};

/// An obstacle of this frame (robot or box) and its ground-truth identity.
struct ObstacleRef {
  int id = 0;
  bool is_robot = true;
  Eigen::Vector2d position_field = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

}  // namespace

CameraRenderer::CameraRenderer(const RenderScene& scene) : room_(Surroundings::generate(scene)) {
  prepareField(scene.field);
}

void CameraRenderer::prepareField(const FieldDimensions& field) {
  field_key_ = fieldKey(field);
  lines_ = fieldLinePolygons(field);
  goals_ = {goalGeometry(field, 1), goalGeometry(field, -1)};
  barriers_ = barrierFaces(field);
}

RenderedFrame CameraRenderer::render(const RenderScene& scene, const CameraView& view,
                                     bool with_masks, std::uint64_t frame_seed) {
  checkView(view);
  if (!room_.matches(scene)) {
    room_ = Surroundings::generate(scene);
    ++room_rebuilds_;
  }
  if (fieldKey(scene.field) != field_key_) prepareField(scene.field);

  RenderedFrame frame;
  const CameraProjector camera(view);
  const Eigen::Vector3d eye = camera.cameraPosition();
  const int w = view.info.width_px;
  const int h = view.info.height_px;
  frame.bgr.create(h, w, CV_8UC3);
  if (with_masks) frame.class_mask.create(h, w, CV_8U);
  cv::Mat* class_mask = with_masks ? &frame.class_mask : nullptr;
  // Obstacle slots per pixel (16 bit: up to kMaxObstacles obstacles), reused between frames.
  slots_.create(h, w, CV_16S);
  slots_.setTo(cv::Scalar(-1));
  cv::Mat& slots = slots_;

  rasterizeBackground(room_, camera, frame.bgr, class_mask);

  // Obstacles of this frame: robots (except the viewer) then boxes, each one slot.
  std::vector<ObstacleRef> obstacles;
  std::vector<Solid> solids;
  std::vector<DrawItem> items;
  std::unordered_set<int> ids;
  auto addObstacle = [&](const ObstacleRef& ref, std::size_t begin) {
    if (!ids.insert(ref.id).second) {
      throw std::invalid_argument("CameraRenderer: obstacle id " + std::to_string(ref.id) +
                                  " used twice (robot and box ids must be unique)");
    }
    const int slot = static_cast<int>(obstacles.size());
    obstacles.push_back(ref);
    // Paint a figure's own parts far to near too (an arm behind the torso, then the torso).
    std::sort(solids.begin() + static_cast<std::ptrdiff_t>(begin), solids.end(),
              [&eye](const Solid& a, const Solid& b) {
                return (a.center - eye).squaredNorm() > (b.center - eye).squaredNorm();
              });
    const Eigen::Vector2d d = ref.position_field - eye.head<2>();
    items.push_back({DrawItem::Kind::solids, d.norm(), begin, solids.size(), slot});
  };
  for (const RenderRobot& robot : scene.robots) {
    if (robot.id == view.robot_id) continue;
    if (obstacles.size() >= kMaxObstacles || !finite(robot.pose) || !(robot.height_m > 0) ||
        !std::isfinite(robot.height_m)) {
      ++frame.skipped_objects;
      continue;
    }
    const std::size_t begin = solids.size();
    appendRobotFigure(robot, solids);
    addObstacle({robot.id, true, robot.pose.translation_m, robotFootprintRadius(robot)}, begin);
  }
  for (const RenderBox& box : scene.boxes) {
    if (obstacles.size() >= kMaxObstacles || !finite(box.pose) || !(box.size_m.x() > 0) ||
        !(box.size_m.y() > 0) || !(box.height_m > 0) || !std::isfinite(box.size_m.x()) ||
        !std::isfinite(box.size_m.y()) || !std::isfinite(box.height_m)) {
      ++frame.skipped_objects;
      continue;
    }
    const std::size_t begin = solids.size();
    const cv::Vec3f color(box.color_bgr[0], box.color_bgr[1], box.color_bgr[2]);
    solids.push_back(
        makeBox({box.pose.translation_m.x(), box.pose.translation_m.y(), 0.5 * box.height_m},
                {0.5 * box.size_m.x(), 0.5 * box.size_m.y(), 0.5 * box.height_m},
                box.pose.rotation_rad, color, ColorClass::background));
    addObstacle({box.id, false, box.pose.translation_m, 0.5 * box.size_m.norm()}, begin);
  }
  if (scene.draw_field) {
    for (std::size_t g = 0; g < goals_.size(); ++g) {
      for (const Solid& part : goals_[g].frame) {
        solids.push_back(part);
        items.push_back({DrawItem::Kind::solids, (part.center - eye).head<2>().norm(),
                         solids.size() - 1, solids.size(), -1});
      }
      items.push_back({DrawItem::Kind::net, (goals_[g].center - eye).head<2>().norm(), g, g, -1});
    }
  }
  if (scene.ball) {
    const RenderBall& ball = *scene.ball;
    if (std::isfinite(ball.position_m.x()) && std::isfinite(ball.position_m.y()) &&
        ball.radius_m > 0 && std::isfinite(ball.radius_m)) {
      items.push_back({DrawItem::Kind::ball, (ball.position_m - eye.head<2>()).norm(), 0, 0, -1});
    } else {
      ++frame.skipped_objects;
    }
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const DrawItem& a, const DrawItem& b) { return a.depth_m > b.depth_m; });

  FramePainter painter(camera, frame.bgr, class_mask, slots, static_cast<int>(obstacles.size()));
  if (scene.draw_field) {
    for (const GroundPolygon& line : lines_) {
      painter.polygon(line, kLineWhite, ColorClass::line_white);
    }
    for (const Face& barrier : barriers_) {
      painter.polygon(barrier.points,
                      barrier.color_bgr * static_cast<float>(faceShade(barrier.normal)),
                      barrier.color_class);
    }
  }
  for (const DrawItem& item : items) {
    switch (item.kind) {
      case DrawItem::Kind::solids:
        for (std::size_t i = item.begin; i < item.end; ++i) painter.solid(solids[i], item.slot);
        break;
      case DrawItem::Kind::net:
        for (const auto& s : goals_[item.begin].net) {
          painter.segment(s[0], s[1], kNet, ColorClass::background);
        }
        break;
      case DrawItem::Kind::ball: {
        const RenderBall& ball = *scene.ball;
        painter.sphere({ball.position_m.x(), ball.position_m.y(), ball.radius_m}, ball.radius_m,
                       kBallOrange, ColorClass::ball_orange);
        break;
      }
    }
  }

  // Ground truth of every obstacle with at least one visible pixel.
  for (int slot = 0; slot < static_cast<int>(obstacles.size()); ++slot) {
    const SlotCoverage coverage = meter_.measure(slots, painter, slot);
    if (coverage.visible_pixels == 0) continue;
    const ObstacleRef& ref = obstacles[static_cast<std::size_t>(slot)];
    GroundTruthObstacle truth;
    truth.id = ref.id;
    truth.is_robot = ref.is_robot;
    truth.position_m = inverseTransformPoint(view.robot_pose, ref.position_field);
    truth.radius_m = ref.radius_m;
    truth.distance_m = truth.position_m.norm();
    truth.bearing_rad = std::atan2(truth.position_m.y(), truth.position_m.x());
    truth.in_view = true;
    truth.box_x_px = coverage.box.x;
    truth.box_y_px = coverage.box.y;
    truth.box_width_px = coverage.box.width;
    truth.box_height_px = coverage.box.height;
    truth.visible_fraction = std::min(1.0, static_cast<double>(coverage.visible_pixels) /
                                               std::max(1, coverage.unoccluded_pixels));
    frame.visible.push_back(truth);
  }
  if (with_masks) {
    frame.id_mask.create(h, w, CV_32S);
    for (int r = 0; r < h; ++r) {
      const std::int16_t* s = slots.ptr<std::int16_t>(r);
      int* out = frame.id_mask.ptr<int>(r);
      for (int c = 0; c < w; ++c)
        out[c] = s[c] < 0 ? -1 : obstacles[static_cast<std::size_t>(s[c])].id;
    }
  }
  sensor_.apply(frame.bgr, scene.lighting, frame_seed);
  return frame;
}

}  // namespace cuefusion::sim2d
