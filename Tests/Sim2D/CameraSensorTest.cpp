// Sensor effects and robustness of the camera renderer: determinism, seeded noise, lighting,
// and bad input.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <stdexcept>

#include "Sim2D/Camera/DemoScenes.h"
#include "Tests/Sim2D/CameraTestScene.h"

namespace cuefusion::sim2d {
namespace {

using namespace testing;

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST(CameraSensor, SameSeedGivesIdenticalBytes) {
  const RenderScene scene = demoMatchScene(5);
  CameraRenderer first(scene);
  CameraRenderer second(scene);
  const CameraView view = demoView(scene, 0, 0.2, 0.2);
  const RenderedFrame a = first.render(scene, view, true, 42);
  const RenderedFrame b = second.render(scene, view, true, 42);
  EXPECT_TRUE(sameBytes(a.bgr, b.bgr));
  EXPECT_TRUE(sameBytes(a.class_mask, b.class_mask));
  EXPECT_TRUE(sameBytes(a.id_mask, b.id_mask));
  ASSERT_EQ(a.visible.size(), b.visible.size());
  for (std::size_t i = 0; i < a.visible.size(); ++i) {
    EXPECT_EQ(a.visible[i].id, b.visible[i].id);
    EXPECT_EQ(a.visible[i].visible_fraction, b.visible[i].visible_fraction);
  }
}

TEST(CameraSensor, FrameSeedChangesOnlyTheNoise) {
  RenderScene scene = demoMatchScene(5);
  scene.lighting.noise_sigma = 4.0;
  CameraRenderer renderer(scene);
  const CameraView view = demoView(scene, 0, 0.0, 0.2);
  const RenderedFrame a = renderer.render(scene, view, true, 1);
  const RenderedFrame b = renderer.render(scene, view, true, 2);
  EXPECT_FALSE(sameBytes(a.bgr, b.bgr));
  EXPECT_TRUE(sameBytes(a.class_mask, b.class_mask));
  // Two independent N(0, 4) samples differ by N(0, 4 * sqrt 2) where nothing clips.
  cv::Mat diff;
  cv::Mat a16, b16;
  a.bgr.convertTo(a16, CV_16S);
  b.bgr.convertTo(b16, CV_16S);
  cv::subtract(a16, b16, diff);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(mean[0], 0.0, 0.2);
  EXPECT_NEAR(stddev[0], 4.0 * std::sqrt(2.0), 0.6);
  // Noise-free rendering is the mean of the noisy one.
  scene.lighting.noise_sigma = 0.0;
  const RenderedFrame clean = renderer.render(scene, view, false, 1);
  cv::Mat c16;
  clean.bgr.convertTo(c16, CV_16S);
  cv::subtract(a16, c16, diff);
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(mean[0], 0.0, 0.3);
  EXPECT_NEAR(stddev[0], 4.0, 0.5);
}

TEST(CameraSensor, GainAndColourCastScaleTheImage) {
  RenderScene scene = quietScene();
  CameraRenderer renderer(scene);
  const CameraView view = viewFrom({{-2.0, 0.0}, 0.0}, 0.2);
  const cv::Scalar normal = cv::mean(renderer.render(scene, view, false, 1).bgr);
  scene.lighting.gain = 0.5;
  const cv::Scalar dim = cv::mean(renderer.render(scene, view, false, 1).bgr);
  scene.lighting.gain = 1.0;
  scene.lighting.color_cast = {1.0, 1.0, 1.3};
  const cv::Scalar warm = cv::mean(renderer.render(scene, view, false, 1).bgr);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(dim[c], 0.5 * normal[c], 1.0);
  EXPECT_NEAR(warm[0], normal[0], 0.01);
  EXPECT_GT(warm[2], 1.2 * normal[2]);
}

TEST(CameraSensor, BlurSmoothsEdges) {
  RenderScene scene = quietScene();
  CameraRenderer renderer(scene);
  const CameraView view = viewFrom({{-2.0, -2.6}, 0.0}, 0.45);
  auto sharpness = [&](double sigma) {
    scene.lighting.blur_sigma_px = sigma;
    cv::Mat grey, dx;
    cv::cvtColor(renderer.render(scene, view, false, 1).bgr, grey, cv::COLOR_BGR2GRAY);
    cv::Sobel(grey, dx, CV_32F, 1, 0);
    return cv::norm(dx, cv::NORM_L1);
  };
  EXPECT_LT(sharpness(1.2), 0.8 * sharpness(0.0));
}

TEST(CameraSensor, UnusableViewIsAClearError) {
  const RenderScene scene = quietScene();
  CameraRenderer renderer(scene);
  CameraView view;  // CameraInfo without focal length
  try {
    renderer.render(scene, view, false, 1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fx_px"), std::string::npos) << e.what();
  }
  view = viewFrom({{0, 0}, 0}, 0.1);
  view.info.width_px = 0;
  EXPECT_THROW(renderer.render(scene, view, false, 1), std::invalid_argument);
}

TEST(CameraSensor, DuplicateObstacleIdsAreRejected) {
  RenderScene scene = quietScene();
  const Pose2D viewer{{-2.0, 0.0}, 0.0};
  scene.robots.push_back(robotAt(3, viewer, {2.0, 0.0}, 0.0));
  RenderBox box;
  box.id = 3;
  scene.boxes.push_back(box);
  CameraRenderer renderer(scene);
  EXPECT_THROW(renderer.render(scene, viewFrom(viewer), false, 1), std::invalid_argument);
}

TEST(CameraSensor, NonFiniteObjectsAreSkippedAndCounted) {
  RenderScene scene = quietScene();
  const Pose2D viewer{{-2.0, 0.0}, 0.0};
  scene.robots.push_back(robotAt(1, viewer, {2.0, 0.0}, 0.0));
  RenderRobot broken = robotAt(2, viewer, {2.5, 0.5}, 0.0);
  broken.pose.translation_m.x() = std::numeric_limits<double>::quiet_NaN();
  scene.robots.push_back(broken);
  scene.ball = RenderBall{{0.0, std::numeric_limits<double>::infinity()}, 0.05};
  CameraRenderer renderer(scene);
  const RenderedFrame frame = renderer.render(scene, viewFrom(viewer), true, 1);
  EXPECT_EQ(frame.skipped_objects, 2);
  ASSERT_EQ(frame.visible.size(), 1u);
  EXPECT_EQ(frame.visible[0].id, 1);
}

TEST(CameraSensor, ChangedRoomIsRegeneratedNotMisdrawn) {
  RenderScene scene = quietScene();
  CameraRenderer renderer(scene);
  const CameraView view = viewFrom({{-2.0, 0.0}, 0.0}, -0.1);
  const RenderedFrame hall = renderer.render(scene, view, false, 1);
  scene.background_style = 1;
  const RenderedFrame office = renderer.render(scene, view, false, 1);
  EXPECT_EQ(renderer.roomRebuilds(), 1);
  EXPECT_FALSE(sameBytes(hall.bgr, office.bgr));
  CameraRenderer fresh(scene);
  EXPECT_TRUE(sameBytes(office.bgr, fresh.render(scene, view, false, 1).bgr));
}

}  // namespace
}  // namespace cuefusion::sim2d
