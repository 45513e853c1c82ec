// Scheme VM's localisation on Sim2D frames: MSERSIFTDetector trained on a few rendered images
// finds a robot rendered at a known place and reports its distance and bearing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "Framework/Math/CameraGeometry.h"
#include "Modules/Perception/Features/ObstacleGeometry.h"
#include "Modules/Perception/MSERSIFTDetector/MSERSIFTDetector.h"
#include "Modules/Perception/VisionLearning/VisionBootstrap.h"
#include "Sim2D/Camera/CameraRenderer.h"

namespace cuefusion {
namespace {

/// A small database from 20 rendered training images with robots at known places (as learn
/// vision, fewer images so that the test stays fast).
features::DescriptorDatabase smallDatabase() {
  vision::DatasetSpec spec = vision::trainingSpec(1);
  spec.with_obstacles = 20;
  spec.without_obstacles = 0;
  spec.masks = false;
  vision::SiftRecognizer recognizer(vision::mserParameters("max_axis", 0.0),
                                    features::DatabaseTrainingParameters{});
  recognizer.train(vision::labelledImages(vision::renderDataset(spec)));
  recognizer.setThreshold(2);
  return recognizer.database();
}

TEST(VmLocalisationTest, OneRobotAtAKnownPlaceGivesItsDistanceAndBearing) {
  const features::DescriptorDatabase database = smallDatabase();
  int with_votes = 0;
  for (const auto& v : database.votes()) with_votes += v.valid() ? 1 : 0;
  EXPECT_GT(with_votes, 50) << "obstacle descriptors with a vote of where their robot is";

  MSERSIFTDetector detector;
  detector.setDatabase(database);
  sim2d::RenderScene scene;  // an SPL field in a hall, never trained on with these poses
  scene.background_seed = 4242;
  sim2d::RenderRobot self;
  self.id = 0;
  scene.robots.push_back(self);
  sim2d::CameraRenderer renderer(scene);
  sim2d::CameraView view;
  view.robot_id = 0;
  view.head_pitch_rad = 0.15;
  view.info = makeCameraInfo(640, 480, 58.0 * std::numbers::pi / 180.0);
  CameraMatrix camera;
  camera.camera_to_robot = cameraToRobot(view.kinematics, 0.0, view.head_pitch_rad);
  camera.valid = true;
  CameraInfo info = view.info;
  detector.info.bind(info);
  detector.camera.bind(camera);

  int located = 0;
  for (const auto& [x, y] : {std::pair{1.5, 0.2}, std::pair{2.2, -0.3}, std::pair{3.0, 0.1}}) {
    sim2d::RenderScene s = scene;
    sim2d::RenderRobot other;
    other.id = 1;
    other.team = sim2d::TeamColor::blue;
    other.pose = {{x, y}, 2.5};
    s.robots.push_back(other);
    CameraImage image;
    image.bgr = renderer.render(s, view, false, 7).bgr;
    detector.image.bind(image);
    FeatureObstaclePercept percept;
    detector.update(percept);
    ASSERT_TRUE(percept.image_processed);
    const double distance = std::hypot(x, y);
    const double bearing = std::atan2(y, x);
    // The report nearest in bearing (other reports are classification errors, scored by
    // experiment table4): bearing within 2 degrees, distance within 30 % (the paper's VM:
    // 87 +- 45 cm at 1.5-4 m; this database is small, the learned one does better: measured by
    // `cuefusion experiment vm-distance`).
    const ImageObstacle* best = nullptr;
    for (const ImageObstacle& o : percept.obstacles)
      if (std::abs(o.bearing_rad - bearing) < 0.12 &&
          (!best || std::abs(o.bearing_rad - bearing) < std::abs(best->bearing_rad - bearing)))
        best = &o;
    if (!best) continue;
    EXPECT_NEAR(best->bearing_rad, bearing, 2.0 * std::numbers::pi / 180.0) << x << "," << y;
    EXPECT_NEAR(best->distance_m, distance, 0.3 * distance) << x << "," << y;
    located += 1;
  }
  EXPECT_GE(located, 2) << "the robot is found at two of three places at least";
}

/// A group whose members voted for `box` (one vote).
features::FeatureGroup votedGroup(const cv::Rect2d& box) {
  features::FeatureGroup g;
  g.members = {0};
  g.box = box;
  g.voted_box = box;
  g.votes = 1;
  return g;
}

TEST(VmLocalisationTest, DecisionKeepsOnlyGroupsVotingForARobotStandingOnTheGround) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * std::numbers::pi / 180.0);
  CameraMatrix camera;
  camera.camera_to_robot = cameraToRobot(HeadKinematics{}, 0.0, 0.2);
  camera.valid = true;
  // A 0.58 m robot standing 2 m ahead: feet and head through the camera.
  const auto feet = projectToImage(camera.camera_to_robot, info, {2.0, 0.0, 0.0});
  const auto head = projectToImage(camera.camera_to_robot, info, {2.0, 0.0, 0.58});
  ASSERT_TRUE(feet && head);
  const double h = feet->y() - head->y();
  const cv::Rect2d standing(feet->x() - 0.15 * h, head->y(), 0.3 * h, h);
  // The same box size floating 1.5 heights higher (a robot's parts voted from a wall), and a
  // box of a quarter of the height with its feet where the robot's are (a 15 cm robot).
  const cv::Rect2d floating(standing.x, standing.y - 1.5 * h, standing.width, h);
  const cv::Rect2d tiny(standing.x, feet->y() - 0.25 * h, standing.width, 0.25 * h);

  features::MatchRule rule;  // the paper's decision: no geometric check
  EXPECT_TRUE(features::plausibleGroup(votedGroup(floating), rule, camera, info));
  rule.max_distance_disagreement = 1.3;
  EXPECT_TRUE(features::plausibleGroup(votedGroup(standing), rule, camera, info));
  EXPECT_FALSE(features::plausibleGroup(votedGroup(floating), rule, camera, info));
  EXPECT_FALSE(features::plausibleGroup(votedGroup(tiny), rule, camera, info));
  features::FeatureGroup no_votes = votedGroup(standing);
  no_votes.votes = 0;
  EXPECT_FALSE(features::plausibleGroup(no_votes, rule, camera, info))
      << "a group without votes has no box to check";
  CameraMatrix unknown;
  EXPECT_FALSE(features::plausibleGroup(votedGroup(standing), rule, unknown, info));

  // The module uses the learned limit when it is tighter than its own.
  features::LocationParameters location;
  location.max_distance_disagreement = 1.8;
  EXPECT_EQ(features::decisionLocation(rule, location).max_distance_disagreement, 1.3);
  EXPECT_EQ(features::decisionLocation(features::MatchRule{}, location).max_distance_disagreement,
            1.8);
}

}  // namespace
}  // namespace cuefusion
