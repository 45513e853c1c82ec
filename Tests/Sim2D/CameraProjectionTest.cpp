// The renderer draws the field where CameraGeometry (used by the perception modules) says it
// is: lines at their projected pixels, robots' boxes around their projected feet and heads.
#include <gtest/gtest.h>

#include "Representations/Perception/ColorClass.h"
#include "Tests/Sim2D/CameraTestScene.h"

namespace cuefusion::sim2d {
namespace {

using namespace testing;

constexpr auto kLine = static_cast<std::uint8_t>(ColorClass::line_white);
constexpr auto kGreen = static_cast<std::uint8_t>(ColorClass::field_green);

Eigen::Vector2d expectedPixel(const CameraView& view, const Eigen::Vector3d& field_point) {
  const Eigen::Vector2d in_robot = inverseTransformPoint(view.robot_pose, field_point.head<2>());
  const auto pixel =
      projectToImage(cameraToRobot(view.kinematics, view.head_yaw_rad, view.head_pitch_rad),
                     view.info, {in_robot.x(), in_robot.y(), field_point.z()});
  EXPECT_TRUE(pixel.has_value());
  return pixel.value_or(Eigen::Vector2d::Zero());
}

TEST(CameraProjection, SidelineLandsOnItsProjectedPixels) {
  const RenderScene scene = quietScene();
  CameraRenderer renderer(scene);
  // Walking along the right sideline, 0.4 m inside it, looking ahead and down.
  const Pose2D pose{{-2.0, -2.6}, 0.0};
  const CameraView view = viewFrom(pose, 0.45);
  const RenderedFrame frame = renderer.render(scene, view, true, 1);
  const double sideline_y = -0.5 * scene.field.width_m;
  int rows_checked = 0;
  for (double x = -1.2; x <= 1.5; x += 0.15) {
    const Eigen::Vector2d p = expectedPixel(view, {x, sideline_y, 0.0});
    const int row = static_cast<int>(std::lround(p.y()));
    const int col = static_cast<int>(std::lround(p.x()));
    if (row < 0 || row >= view.info.height_px || col < 1 || col >= view.info.width_px - 1) continue;
    ASSERT_EQ(frame.class_mask.at<std::uint8_t>(row, col), kLine) << "x " << x;
    // The white run in this row is centred on the line's projection (an image row is an
    // affine image of a ground line for a camera without roll, so midpoints are preserved).
    int a = col, b = col;
    while (a > 0 && frame.class_mask.at<std::uint8_t>(row, a - 1) == kLine) --a;
    while (b + 1 < view.info.width_px && frame.class_mask.at<std::uint8_t>(row, b + 1) == kLine)
      ++b;
    if (a == 0 || b == view.info.width_px - 1) continue;
    EXPECT_NEAR(0.5 * (a + b), p.x(), 1.0) << "row " << row;
    EXPECT_EQ(frame.class_mask.at<std::uint8_t>(row, a - 1), kGreen);  // carpet inside the line
    // The run is as wide as the line's 5 cm, projected at this row (cv::fillConvexPoly
    // includes both edge pixels: up to one pixel more).
    const Eigen::Vector2d edge = expectedPixel(view, {x, sideline_y + 0.025, 0.0});
    const Eigen::Vector2d other = expectedPixel(view, {x, sideline_y - 0.025, 0.0});
    EXPECT_NEAR(b - a + 1, std::abs(edge.x() - other.x()) + 0.5, 1.6) << "row " << row;
    // And it is white in the image.
    const cv::Vec3b pixel = frame.bgr.at<cv::Vec3b>(row, col);
    EXPECT_GT(pixel[0] + pixel[1] + pixel[2], 3 * 200);
    ++rows_checked;
  }
  EXPECT_GE(rows_checked, 8);
}

TEST(CameraProjection, PenaltyMarkCentreIsWhite) {
  const RenderScene scene = quietScene();
  CameraRenderer renderer(scene);
  const double mark_x = 0.5 * scene.field.length_m - scene.field.penalty_mark_distance_m;
  const CameraView view = viewFrom({{mark_x - 1.2, 0.3}, 0.0}, 0.5);
  const RenderedFrame frame = renderer.render(scene, view, true, 1);
  const Eigen::Vector2d p = expectedPixel(view, {mark_x, 0.0, 0.0});
  const int row = static_cast<int>(std::lround(p.y()));
  const int col = static_cast<int>(std::lround(p.x()));
  ASSERT_TRUE(cv::Rect(0, 0, 640, 480).contains({col, row}));
  EXPECT_EQ(frame.class_mask.at<std::uint8_t>(row, col), kLine);
  // 8 cm beside the mark's centre is carpet again (the cross arms are 10 cm long).
  const Eigen::Vector2d q = expectedPixel(view, {mark_x + 0.04, 0.04, 0.0});
  EXPECT_EQ(frame.class_mask.at<std::uint8_t>(static_cast<int>(std::lround(q.y())),
                                              static_cast<int>(std::lround(q.x()))),
            kGreen);
}

TEST(CameraProjection, RobotBoxSpansItsProjectedFeetAndHead) {
  RenderScene scene = quietScene();
  const Pose2D viewer{{-2.0, 0.0}, 0.0};
  scene.robots.push_back(robotAt(3, viewer, {2.0, 0.3}, std::numbers::pi));
  CameraRenderer renderer(scene);
  const CameraView view = viewFrom(viewer, 0.15);
  const RenderedFrame frame = renderer.render(scene, view, true, 1);
  const GroundTruthObstacle* truth = findVisible(frame, 3);
  ASSERT_NE(truth, nullptr);
  const Eigen::Vector2d base = expectedPixel(view, {0.0, 0.3, 0.0});
  const Eigen::Vector2d top = expectedPixel(view, {0.0, 0.3, 0.58});
  EXPECT_LE(truth->box_x_px, base.x());
  EXPECT_GE(truth->box_x_px + truth->box_width_px, base.x());
  // The head's crown is the highest point; the feet reach a little nearer than the centre.
  EXPECT_NEAR(truth->box_y_px, top.y(), 4.0);
  EXPECT_GE(truth->box_y_px + truth->box_height_px, base.y());
  EXPECT_LE(truth->box_y_px + truth->box_height_px, base.y() + 15);
  EXPECT_NEAR(truth->distance_m, std::hypot(2.0, 0.3), 1e-9);
  EXPECT_NEAR(truth->bearing_rad, std::atan2(0.3, 2.0), 1e-9);
  EXPECT_TRUE(truth->is_robot);
}

TEST(CameraProjection, SmallImageScalesTheSameScene) {
  RenderScene scene = quietScene();
  const Pose2D viewer{{-2.0, 0.0}, 0.0};
  scene.robots.push_back(robotAt(4, viewer, {2.5, -0.4}, 0.0));
  CameraRenderer renderer(scene);
  const RenderedFrame large = renderer.render(scene, viewFrom(viewer, 0.15), true, 1);
  const RenderedFrame small = renderer.render(scene, viewFrom(viewer, 0.15, 320, 240), true, 1);
  ASSERT_EQ(small.bgr.cols, 320);
  ASSERT_EQ(small.bgr.rows, 240);
  ASSERT_EQ(small.class_mask.size(), cv::Size(320, 240));
  const GroundTruthObstacle* a = findVisible(large, 4);
  const GroundTruthObstacle* b = findVisible(small, 4);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  // Pixel centres: u_small = (u_large + 0.5) / 2 - 0.5.
  EXPECT_NEAR(b->box_x_px, (a->box_x_px + 0.5) / 2 - 0.5, 1.5);
  EXPECT_NEAR(b->box_width_px, a->box_width_px / 2.0, 1.5);
  EXPECT_NEAR(b->box_height_px, a->box_height_px / 2.0, 1.5);
  EXPECT_NEAR(b->visible_fraction, 1.0, 1e-9);
}

}  // namespace
}  // namespace cuefusion::sim2d
