// CameraMatrixProvider and the camera geometry it relies on, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "Framework/Math/CameraGeometry.h"
#include "Modules/Perception/CameraMatrixProvider/CameraMatrixProvider.h"

namespace cuefusion {
namespace {

CameraMatrixProviderParameters untilted() {
  CameraMatrixProviderParameters p;
  p.camera_tilt_rad = 0.0;
  return p;
}

CameraMatrix provide(const CameraMatrixProviderParameters& p, double yaw, double pitch) {
  CameraMatrixProvider provider;
  provider.setParameters(p);
  JointAngles joints;
  joints.head_yaw_rad = yaw;
  joints.head_pitch_rad = pitch;
  provider.joints.bind(joints);
  CameraMatrix out;
  provider.update(out);
  return out;
}

TEST(CameraMatrixProvider, CameraSitsOnTheNeckLookingForwardAtZeroJoints) {
  const CameraMatrix m = provide(untilted(), 0.0, 0.0);
  ASSERT_TRUE(m.valid);
  // 0.4265 m neck + 0.0679 m up, 0.0539 m forward.
  EXPECT_NEAR(m.camera_to_robot.translation().x(), 0.0539, 1e-12);
  EXPECT_NEAR(m.camera_to_robot.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(m.camera_to_robot.translation().z(), 0.4944, 1e-12);
  // Optical z is robot forward, optical x robot right, optical y robot down.
  const Eigen::Matrix3d r = m.camera_to_robot.linear();
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_TRUE(r.col(1).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
}

TEST(CameraMatrixProvider, PitchRotatesTheCameraOffsetAboutTheNeck) {
  const CameraMatrix m = provide(untilted(), 0.0, 0.3);
  ASSERT_TRUE(m.valid);
  // x = 0.0539 cos 0.3 + 0.0679 sin 0.3, z = 0.4265 - 0.0539 sin 0.3 + 0.0679 cos 0.3.
  EXPECT_NEAR(m.camera_to_robot.translation().x(), 0.0715585, 1e-6);
  EXPECT_NEAR(m.camera_to_robot.translation().z(), 0.4754388, 1e-6);
  // Positive pitch looks down: the optical axis points forward and down by 0.3 rad.
  const Eigen::Vector3d axis = m.camera_to_robot.linear().col(2);
  EXPECT_NEAR(std::atan2(-axis.z(), axis.x()), 0.3, 1e-12);
}

TEST(CameraMatrixProvider, RejectsNanAndOutOfLimitJointsWithACounter) {
  CameraMatrixProvider provider;
  JointAngles joints;
  provider.joints.bind(joints);
  CameraMatrix out;
  joints.head_pitch_rad = std::numeric_limits<double>::quiet_NaN();
  provider.update(out);
  EXPECT_FALSE(out.valid);
  joints.head_pitch_rad = 0.1;
  joints.head_yaw_rad = 3.0;
  out = {};
  provider.update(out);
  EXPECT_FALSE(out.valid);
  EXPECT_EQ(provider.rejectedTotal(), 2);
  joints.head_yaw_rad = 0.2;
  provider.update(out);
  EXPECT_TRUE(out.valid);
  EXPECT_EQ(provider.rejectedTotal(), 2);
}

TEST(CameraGeometry, OpticalAxisMeetsTheGroundWhereTheHandComputationSays) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const double pitch = 0.3;
  const Eigen::Isometry3d t = provide(untilted(), 0.0, pitch).camera_to_robot;
  // From (0.0715585, 0, 0.4754388) down at 0.3 rad: x = 0.0715585 + 0.4754388 / tan 0.3.
  const double ground_x = 0.0715585 + 0.4754388 / std::tan(0.3);
  const auto pixel = projectToImage(t, info, {ground_x, 0.0, 0.0});
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 319.5, 1e-3);
  EXPECT_NEAR(pixel->y(), 239.5, 1e-3);
  const auto back = imageToPlane(t, info, {319.5, 239.5});
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->x(), ground_x, 1e-5);
  EXPECT_NEAR(back->y(), 0.0, 1e-9);
  // The top row looks atan(239.5 / f) = 0.3205 rad up from the axis: above the horizon.
  EXPECT_FALSE(imageToPlane(t, info, {319.5, 0.0}).has_value());
}

TEST(CameraGeometry, FocalLengthFollowsTheDiagonalFieldOfView) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  // Diagonal 800 px over 58 deg: f = 400 / tan 29 deg = 721.6 px.
  EXPECT_NEAR(info.fx_px, 400.0 / std::tan(29.0 * M_PI / 180.0), 1e-9);
  EXPECT_NEAR(info.horizontal_fov_rad, 2.0 * std::atan(0.8 * std::tan(29.0 * M_PI / 180.0)), 1e-9);
}

TEST(CameraGeometry, BearingOfAColumnIsItsAngleFromTheOpticalAxis) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = provide(untilted(), 0.0, 0.0).camera_to_robot;
  EXPECT_NEAR(bearingOfPixel(t, info, {319.5, 239.5}), 0.0, 1e-12);
  // 100 px right of the centre the ray turns by theta = atan(100 / f); the bearing is that of
  // its point 20 m out, seen from the robot origin 5.39 cm behind the camera.
  const double theta = std::atan(100.0 / info.fx_px);
  const double expected = std::atan2(20.0 * std::sin(theta), 0.0539 + 20.0 * std::cos(theta));
  EXPECT_NEAR(bearingOfPixel(t, info, {419.5, 239.5}), -expected, 1e-12);
  EXPECT_NEAR(bearingOfPixel(t, info, {219.5, 239.5}), expected, 1e-12);
  // The head yaw adds to the bearing of the image centre exactly (the camera turns with it).
  const Eigen::Isometry3d turned = provide(untilted(), 0.5, 0.2).camera_to_robot;
  EXPECT_NEAR(bearingOfPixel(turned, info, {319.5, 239.5}), 0.5, 1e-12);
}

TEST(CameraGeometry, BearingAtDistanceIsSeenFromTheRobotOriginNotFromTheCamera) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = provide(CameraMatrixProviderParameters{}, 0.9, 0.3).camera_to_robot;
  for (const double d : {0.8, 2.0, 3.5}) {
    for (const double off_axis : {-0.4, -0.15, 0.0, 0.2, 0.4}) {
      const double bearing = 0.9 + off_axis;
      const Eigen::Vector2d ground = d * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
      const auto pixel = projectToImage(t, info, {ground.x(), ground.y(), 0.29});
      ASSERT_TRUE(pixel.has_value());
      EXPECT_NEAR(bearingAtDistance(t, info, *pixel, d), bearing, 1e-9) << d << " " << off_axis;
      const auto point = groundPointAtDistance(t, info, *pixel, d);
      ASSERT_TRUE(point.has_value());
      EXPECT_NEAR((*point - ground).norm(), 0.0, 1e-9);
      // The ray's far point is seen from the camera, 5.4 cm ahead of the origin along the
      // head's axis: off the axis, its bearing exaggerates the angle by about
      // offset x sin(angle) / distance.
      const double far_error = bearingOfPixel(t, info, *pixel) - bearing;
      if (std::abs(off_axis) >= 0.15) {
        EXPECT_GT(off_axis > 0.0 ? far_error : -far_error,
                  0.5 * 0.054 * std::abs(std::sin(off_axis)) / d)
            << d << " " << off_axis;
      }
    }
  }
  // Nearer than the ray ever gets in front of the camera: no point, the far-point bearing.
  const Eigen::Vector2d centre(319.5, 239.5);
  EXPECT_FALSE(groundPointAtDistance(t, info, centre, 0.01).has_value());
  EXPECT_FALSE(groundPointAtDistance(t, info, centre, -1.0).has_value());
  EXPECT_DOUBLE_EQ(bearingAtDistance(t, info, centre, 0.01), bearingOfPixel(t, info, centre));
}

TEST(CameraGeometry, DistanceFromKnownHeightInvertsTheProjection) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = provide(CameraMatrixProviderParameters{}, 0.3, 0.25).camera_to_robot;
  for (const double d : {0.8, 1.5, 2.5, 4.0}) {
    const Eigen::Vector2d ground = d * Eigen::Vector2d(std::cos(0.25), std::sin(0.25));
    const auto top = projectToImage(t, info, {ground.x(), ground.y(), 0.58});
    const auto bottom = projectToImage(t, info, {ground.x(), ground.y(), 0.0});
    ASSERT_TRUE(top && bottom);
    const auto distance =
        distanceFromHeight(t, info, 0.5 * (top->x() + bottom->x()), top->y(), bottom->y(), 0.58);
    ASSERT_TRUE(distance.has_value());
    EXPECT_NEAR(*distance, d, 0.01 * d) << "at " << d << " m";
  }
  // Straight ahead at zero pitch the pinhole relation holds: span = f * H / depth.
  const Eigen::Isometry3d level = provide(untilted(), 0.0, 0.0).camera_to_robot;
  const double depth = 2.0 - 0.0539;
  const double span = info.fy_px * 0.58 / depth;
  const auto d = distanceFromHeight(level, info, 319.5, 239.5 - span / 2, 239.5 + span / 2, 0.58);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 2.0, 0.01);
  EXPECT_FALSE(distanceFromHeight(level, info, 319.5, 100.0, 100.0, 0.58).has_value());
}

}  // namespace
}  // namespace cuefusion

// Against Sim2D's renderer: a robot rendered at a known place gives back its distance (from
// its box height) and bearing (from the box centre) through the provider's camera matrix.
#include "Sim2D/Camera/CameraRenderer.h"

namespace cuefusion {
namespace {

TEST(CameraMatrixProvider, RecoversDistanceAndBearingOfARobotRenderedBySim2D) {
  sim2d::RenderScene scene;
  scene.lighting.noise_sigma = 0.0;
  sim2d::RenderRobot self;
  self.id = 0;
  scene.robots.push_back(self);
  sim2d::CameraRenderer renderer(scene);
  sim2d::CameraView view;
  view.robot_id = 0;
  view.head_pitch_rad = 0.1;
  view.head_yaw_rad = 0.1;
  view.info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const CameraMatrix m =
      provide(CameraMatrixProviderParameters{}, view.head_yaw_rad, view.head_pitch_rad);
  ASSERT_TRUE(m.valid);
  for (const auto& [x, y] : {std::pair{2.0, 0.4}, std::pair{1.6, -0.1}, std::pair{3.0, 0.5}}) {
    sim2d::RenderScene s = scene;
    sim2d::RenderRobot other;
    other.id = 1;
    other.pose = {{x, y}, 2.0};
    s.robots.push_back(other);
    const sim2d::RenderedFrame frame = renderer.render(s, view, false, 1);
    const GroundTruthObstacle* truth = nullptr;
    for (const auto& o : frame.visible)
      if (o.id == 1) truth = &o;
    ASSERT_NE(truth, nullptr) << x << "," << y;
    ASSERT_GT(truth->visible_fraction, 0.99);
    const double u = truth->box_x_px + 0.5 * (truth->box_width_px - 1);
    const auto distance = distanceFromHeight(m.camera_to_robot, view.info, u, truth->box_y_px - 0.5,
                                             truth->box_y_px + truth->box_height_px - 0.5, 0.58);
    ASSERT_TRUE(distance.has_value());
    // The box's bottom edge is the front of the feet, up to the footprint radius (~0.15 m)
    // nearer than the robot's centre that the ground truth measures to.
    EXPECT_NEAR(*distance, std::hypot(x, y) - 0.05, 0.12) << x << "," << y;
    const double bearing = bearingAtDistance(
        m.camera_to_robot, view.info, {u, truth->box_y_px + 0.5 * truth->box_height_px}, *distance);
    EXPECT_NEAR(bearing, std::atan2(y, x), 0.03) << x << "," << y;
  }
}

}  // namespace
}  // namespace cuefusion
