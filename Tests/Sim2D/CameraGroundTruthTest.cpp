// Per-frame ground truth of the camera renderer: boxes match the masks pixel for pixel,
// occlusion lowers the visible fraction, team colours and views differ, hidden robots are
// absent, and the masks agree with each other.
#include <gtest/gtest.h>

#include <random>

#include "Representations/Perception/ColorClass.h"
#include "Tests/Sim2D/CameraTestScene.h"

namespace cuefusion::sim2d {
namespace {

using namespace testing;

const Pose2D kViewer{{-2.0, 0.0}, 0.0};

struct GroundTruthFixture : ::testing::Test {
  RenderScene scene = quietScene();
  RenderedFrame render(double pitch = 0.15) {
    CameraRenderer renderer(scene);
    return renderer.render(scene, viewFrom(kViewer, pitch), true, 1);
  }
};

TEST_F(GroundTruthFixture, BoxIsTheTightBoxOfTheIdMask) {
  scene.robots.push_back(robotAt(1, kViewer, {1.6, 0.4}, 2.0));
  scene.robots.push_back(robotAt(2, kViewer, {3.0, -0.5}, -1.0, TeamColor::blue));
  RenderBox desk;
  desk.id = 50;
  desk.pose = {transformPoint(kViewer, {4.0, 1.2}), 0.3};
  scene.boxes.push_back(desk);
  const RenderedFrame frame = render();
  ASSERT_EQ(frame.visible.size(), 3u);
  for (const GroundTruthObstacle& truth : frame.visible) {
    const MaskStats stats = maskStats<int>(frame.id_mask, truth.id);
    ASSERT_GT(stats.count, 0) << truth.id;
    EXPECT_EQ(stats.box,
              cv::Rect(truth.box_x_px, truth.box_y_px, truth.box_width_px, truth.box_height_px))
        << truth.id;
    EXPECT_TRUE(truth.in_view);
  }
  const GroundTruthObstacle* box = findVisible(frame, 50);
  ASSERT_NE(box, nullptr);
  EXPECT_FALSE(box->is_robot);
  EXPECT_NEAR(box->distance_m, std::hypot(4.0, 1.2), 1e-9);
}

TEST_F(GroundTruthFixture, UnoccludedRobotInsideTheImageIsFullyVisible) {
  scene.robots.push_back(robotAt(1, kViewer, {2.5, 0.2}, 0.7));
  const RenderedFrame frame = render();
  const GroundTruthObstacle* truth = findVisible(frame, 1);
  ASSERT_NE(truth, nullptr);
  EXPECT_NEAR(truth->visible_fraction, 1.0, 1e-9);
}

TEST_F(GroundTruthFixture, OccludedRobotHasSmallerFractionAndACutBox) {
  scene.robots.push_back(robotAt(2, kViewer, {3.5, 0.1}, 0.0, TeamColor::blue));
  const RenderedFrame alone = render();
  scene.robots.push_back(robotAt(1, kViewer, {1.8, 0.0}, 0.0));
  const RenderedFrame both = render();
  const GroundTruthObstacle* far_alone = findVisible(alone, 2);
  const GroundTruthObstacle* far_hidden = findVisible(both, 2);
  const GroundTruthObstacle* near = findVisible(both, 1);
  ASSERT_NE(far_alone, nullptr);
  ASSERT_NE(near, nullptr);
  EXPECT_NEAR(far_alone->visible_fraction, 1.0, 1e-9);
  EXPECT_NEAR(near->visible_fraction, 1.0, 1e-9);
  if (far_hidden != nullptr) {  // only a sliver may remain
    EXPECT_LT(far_hidden->visible_fraction, 0.5);
    const cv::Rect cut(far_hidden->box_x_px, far_hidden->box_y_px, far_hidden->box_width_px,
                       far_hidden->box_height_px);
    const cv::Rect full(far_alone->box_x_px, far_alone->box_y_px, far_alone->box_width_px,
                        far_alone->box_height_px);
    EXPECT_LT(cut.area(), full.area());
    EXPECT_EQ(cut & full, cut);
  }
  // The near robot covers the far one: the far robot's pixels in `alone` are the near robot's
  // (or the far robot's few remaining ones) in `both`.
  const MaskStats far_pixels = maskStats<int>(alone.id_mask, 2);
  const MaskStats near_pixels = maskStats<int>(both.id_mask, 1);
  EXPECT_GT(near_pixels.count, far_pixels.count);
}

TEST_F(GroundTruthFixture, PartlyOccludedRobotFractionMatchesItsPixels) {
  scene.robots.push_back(robotAt(2, kViewer, {3.2, 0.25}, 0.0));
  const RenderedFrame alone = render();
  scene.robots.push_back(robotAt(1, kViewer, {1.8, 0.05}, 1.57, TeamColor::blue));
  const RenderedFrame both = render();
  const GroundTruthObstacle* hidden = findVisible(both, 2);
  ASSERT_NE(hidden, nullptr);
  const double expected = static_cast<double>(maskStats<int>(both.id_mask, 2).count) /
                          maskStats<int>(alone.id_mask, 2).count;
  EXPECT_GT(expected, 0.05);
  EXPECT_LT(expected, 0.95);
  EXPECT_NEAR(hidden->visible_fraction, expected, 1e-9);
  // Its box is cut to the visible part.
  const GroundTruthObstacle* whole = findVisible(alone, 2);
  ASSERT_NE(whole, nullptr);
  const cv::Rect cut(hidden->box_x_px, hidden->box_y_px, hidden->box_width_px,
                     hidden->box_height_px);
  const cv::Rect full(whole->box_x_px, whole->box_y_px, whole->box_width_px, whole->box_height_px);
  EXPECT_LT(cut.area(), full.area());
  EXPECT_EQ(cut & full, cut);
}

TEST_F(GroundTruthFixture, RobotCutByTheImageBorderCountsItsHiddenPart) {
  // At the left image border: about half outside the horizontal field of view.
  const double half_fov =
      0.5 * makeCameraInfo(640, 480, 58.0 * std::numbers::pi / 180).horizontal_fov_rad;
  const double d = 2.0;
  scene.robots.push_back(robotAt(1, kViewer, {d, d * std::tan(half_fov + 0.03)}, 0.0));
  const RenderedFrame frame = render();
  const GroundTruthObstacle* truth = findVisible(frame, 1);
  ASSERT_NE(truth, nullptr);
  EXPECT_EQ(truth->box_x_px, 0);
  EXPECT_GT(truth->visible_fraction, 0.05);
  EXPECT_LT(truth->visible_fraction, 0.9);
}

TEST_F(GroundTruthFixture, TeamColoursArePresentAndDistinct) {
  scene.robots.push_back(robotAt(1, kViewer, {2.0, 0.5}, std::numbers::pi, TeamColor::red));
  scene.robots.push_back(robotAt(2, kViewer, {2.0, -0.5}, std::numbers::pi, TeamColor::blue));
  const RenderedFrame frame = render();
  const auto red = static_cast<std::uint8_t>(ColorClass::robot_red);
  const auto blue = static_cast<std::uint8_t>(ColorClass::robot_blue);
  int red_on[4] = {0, 0, 0, 0}, blue_on[4] = {0, 0, 0, 0};  // by id + 1
  cv::Vec3d red_mean(0, 0, 0), blue_mean(0, 0, 0);
  for (int r = 0; r < frame.bgr.rows; ++r) {
    for (int c = 0; c < frame.bgr.cols; ++c) {
      const int id = frame.id_mask.at<int>(r, c);
      const std::uint8_t cls = frame.class_mask.at<std::uint8_t>(r, c);
      const cv::Vec3b px = frame.bgr.at<cv::Vec3b>(r, c);
      if (cls == red) {
        ++red_on[id + 1];
        red_mean += cv::Vec3d(px[0], px[1], px[2]);
      }
      if (cls == blue) {
        ++blue_on[id + 1];
        blue_mean += cv::Vec3d(px[0], px[1], px[2]);
      }
    }
  }
  EXPECT_GT(red_on[2], 200);  // red parts on robot 1
  EXPECT_EQ(red_on[3], 0);    // none on the blue robot
  EXPECT_EQ(red_on[0], 0);    // red class only on robots (people's shirts are background)
  EXPECT_GT(blue_on[3], 200);
  EXPECT_EQ(blue_on[2], 0);
  red_mean /= red_on[2];
  blue_mean /= blue_on[3];
  EXPECT_GT(red_mean[2], 2.0 * red_mean[0]);    // red: R well above B
  EXPECT_GT(blue_mean[0], 2.0 * blue_mean[2]);  // blue: B well above R
}

/// Team-coloured and dark (visor) pixels of robot 1 seen with the given relative heading.
struct ViewCounts {
  int team = 0;
  int dark = 0;
  cv::Rect box;
  cv::Mat crop;
};

ViewCounts viewOfRobot(double relative_heading) {
  RenderScene scene = quietScene();
  scene.robots.push_back(robotAt(1, kViewer, {1.5, 0.0}, relative_heading));
  CameraRenderer renderer(scene);
  const RenderedFrame frame = renderer.render(scene, viewFrom(kViewer, 0.15), true, 1);
  ViewCounts counts;
  const GroundTruthObstacle* truth = findVisible(frame, 1);
  if (truth == nullptr) return counts;
  counts.box =
      cv::Rect(truth->box_x_px, truth->box_y_px, truth->box_width_px, truth->box_height_px);
  for (int r = 0; r < frame.bgr.rows; ++r) {
    for (int c = 0; c < frame.bgr.cols; ++c) {
      if (frame.id_mask.at<int>(r, c) != 1) continue;
      if (frame.class_mask.at<std::uint8_t>(r, c) ==
          static_cast<std::uint8_t>(ColorClass::robot_red)) {
        ++counts.team;
      }
      const cv::Vec3b px = frame.bgr.at<cv::Vec3b>(r, c);
      if (px[0] + px[1] + px[2] < 3 * 60) ++counts.dark;
    }
  }
  cv::resize(frame.bgr(counts.box), counts.crop, cv::Size(32, 96));
  return counts;
}

TEST(CameraViews, FrontSideAndBackDiffer) {
  const ViewCounts front = viewOfRobot(std::numbers::pi);  // facing the camera
  const ViewCounts back = viewOfRobot(0.0);                // facing away
  const ViewCounts side = viewOfRobot(std::numbers::pi / 2);
  ASSERT_GT(front.team, 0);
  ASSERT_GT(back.team, 0);
  // The chest patch is only in front; the visor and eyes only in front.
  EXPECT_GT(front.team, back.team + 300);
  EXPECT_GT(front.dark, back.dark + 100);
  // Seen from the side, the figure is narrower (shoulder width vs torso depth).
  EXPECT_LT(side.box.width, 0.8 * front.box.width);
  // And the three appearances differ as images.
  EXPECT_GT(cv::norm(front.crop, back.crop, cv::NORM_L1) / front.crop.total(), 20.0);
}

TEST_F(GroundTruthFixture, RobotsBehindOrBesideTheCameraAreNotDrawn) {
  scene.robots.push_back(robotAt(1, kViewer, {-1.0, 0.0}, 0.0));  // behind
  scene.robots.push_back(robotAt(2, kViewer, {0.3, 1.5}, 0.0));   // far outside the view, left
  scene.robots.push_back(robotAt(0, kViewer, {0.0, 0.0}, 0.0));   // the viewer itself
  const RenderedFrame frame = render();
  EXPECT_TRUE(frame.visible.empty());
  EXPECT_EQ(maskStats<int>(frame.id_mask, -1).count, 640 * 480);
  for (int r = 0; r < frame.class_mask.rows; ++r) {
    for (int c = 0; c < frame.class_mask.cols; ++c) {
      ASSERT_NE(frame.class_mask.at<std::uint8_t>(r, c),
                static_cast<std::uint8_t>(ColorClass::robot_white));
    }
  }
}

TEST_F(GroundTruthFixture, ClassAndIdMasksAgree) {
  scene.robots.push_back(robotAt(1, kViewer, {1.6, 0.4}, 2.0));
  scene.robots.push_back(robotAt(2, kViewer, {2.6, -0.3}, -1.0, TeamColor::blue));
  scene.ball = RenderBall{transformPoint(kViewer, {1.2, 0.0}), 0.05};
  const RenderedFrame frame = render();
  int ball = 0;
  for (int r = 0; r < frame.bgr.rows; ++r) {
    for (int c = 0; c < frame.bgr.cols; ++c) {
      const auto cls = static_cast<ColorClass>(frame.class_mask.at<std::uint8_t>(r, c));
      const bool robot_class = cls == ColorClass::robot_white || cls == ColorClass::robot_red ||
                               cls == ColorClass::robot_blue;
      ASSERT_EQ(robot_class, frame.id_mask.at<int>(r, c) >= 0) << r << "," << c;
      ball += cls == ColorClass::ball_orange;
    }
  }
  EXPECT_GT(ball, 50);
}

}  // namespace
}  // namespace cuefusion::sim2d

namespace cuefusion::sim2d {
namespace {

using namespace testing;

// Random robots (some touching the camera, some behind it), random head angles within the
// NAO's limits and a viewer anywhere on the carpet: the ground truth stays consistent.
TEST(CameraRandomViews, GroundTruthIsConsistentEverywhere) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> x(-5.0, 5.0), y(-3.5, 3.5), angle(-3.14, 3.14);
  std::uniform_real_distribution<double> yaw(-2.0, 2.0), pitch(-0.6, 0.5), near(0.15, 1.0);
  RenderScene scene = quietScene();
  CameraRenderer renderer(scene);
  int visible_total = 0;
  for (int trial = 0; trial < 40; ++trial) {
    scene.robots.clear();
    const Pose2D viewer{{x(rng), y(rng)}, angle(rng)};
    scene.robots.push_back(robotAt(0, viewer, {0.0, 0.0}, 0.0));
    scene.robots.push_back(robotAt(1, viewer, {near(rng), 0.1}, angle(rng)));  // very close
    for (int id = 2; id < 8; ++id) {
      scene.robots.push_back(
          {id, {{x(rng), y(rng)}, angle(rng)}, id % 2 ? TeamColor::blue : TeamColor::red});
    }
    const CameraView view = viewFrom(viewer, pitch(rng), 320, 240, yaw(rng));
    const RenderedFrame frame = renderer.render(scene, view, true, trial);
    ASSERT_EQ(frame.bgr.size(), cv::Size(320, 240));
    for (const GroundTruthObstacle& truth : frame.visible) {
      const cv::Rect box(truth.box_x_px, truth.box_y_px, truth.box_width_px, truth.box_height_px);
      ASSERT_EQ(box & cv::Rect(0, 0, 320, 240), box) << "trial " << trial;
      EXPECT_GT(truth.visible_fraction, 0.0);
      EXPECT_LE(truth.visible_fraction, 1.0);
      EXPECT_EQ(maskStats<int>(frame.id_mask, truth.id).box, box) << "trial " << trial;
      EXPECT_NE(truth.id, 0);
      ++visible_total;
    }
  }
  EXPECT_GE(visible_total, 15);  // not vacuous
}

}  // namespace
}  // namespace cuefusion::sim2d
