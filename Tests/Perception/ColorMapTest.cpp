// Scheme VC: colour-table learning, segmentation, robot detection and degraded input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "Framework/Error.h"
#include "Framework/Math/CameraGeometry.h"
#include "Modules/Perception/Color/ColorSegmenter.h"
#include "Modules/Perception/Color/ColorTableLearner.h"
#include "Modules/Perception/Color/RobotColorDetector.h"
#include "Modules/Perception/ColorMap/ColorMap.h"

namespace cuefusion {
namespace {

ColorClass classOfBgr(const ColorTable& table, cv::Vec3b bgr) {
  cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2]));
  cv::Mat labels;
  table.classifyBgr(pixel, labels);
  return static_cast<ColorClass>(labels.at<std::uint8_t>(0, 0));
}

/// Three vertical stripes of known colours with their classes, plus light noise.
void stripes(cv::Mat& bgr, cv::Mat& classes) {
  bgr.create(60, 90, CV_8UC3);
  classes.create(60, 90, CV_8U);
  const cv::Vec3b colours[] = {{40, 140, 50}, {30, 30, 200}, {230, 230, 230}};
  const ColorClass labels[] = {ColorClass::field_green, ColorClass::robot_red,
                               ColorClass::robot_white};
  cv::RNG rng(7);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 90; ++x) {
      const int s = x / 30;
      cv::Vec3b c = colours[s];
      for (int k = 0; k < 3; ++k) c[k] = cv::saturate_cast<std::uint8_t>(c[k] + rng.uniform(-3, 4));
      bgr.at<cv::Vec3b>(y, x) = c;
      classes.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(labels[s]);
    }
}

TEST(ColorTableLearner, KnownColoursGetTheirLabelsAndUnseenColoursStayUnknown) {
  cv::Mat bgr, classes;
  stripes(bgr, classes);
  ColorTableLearner learner;
  learner.addBgr(bgr, classes);
  EXPECT_EQ(learner.samples(), 60 * 90);
  ColorTableLearningParameters p;
  p.smoothing_iterations = 0;
  const ColorTable table = learner.learn(p);
  EXPECT_EQ(classOfBgr(table, {40, 140, 50}), ColorClass::field_green);
  EXPECT_EQ(classOfBgr(table, {30, 30, 200}), ColorClass::robot_red);
  EXPECT_EQ(classOfBgr(table, {230, 230, 230}), ColorClass::robot_white);
  EXPECT_EQ(classOfBgr(table, {200, 60, 20}), ColorClass::unknown);  // blue: never seen
  const auto per_class = table.cellsPerClass();
  EXPECT_GT(per_class[static_cast<std::size_t>(ColorClass::robot_red)], 0);
  EXPECT_EQ(per_class[static_cast<std::size_t>(ColorClass::robot_blue)], 0);
}

TEST(ColorTableLearner, SmoothingFillsEmptyNeighbourCellsOnly) {
  ColorTableLearner learner;
  // One YUV cell learned as red, densely; its neighbours get nothing.
  for (int i = 0; i < 10; ++i) learner.add(100, 100, 200, ColorClass::robot_red);
  ColorTableLearningParameters p;
  p.min_neighbours = 1;
  p.smoothing_iterations = 0;
  EXPECT_EQ(learner.learn(p).classify(104, 100, 200), ColorClass::unknown);
  p.smoothing_iterations = 1;
  const ColorTable smoothed = learner.learn(p);
  EXPECT_EQ(smoothed.classify(104, 100, 200), ColorClass::robot_red);  // face neighbour
  EXPECT_EQ(smoothed.classify(104, 104, 200), ColorClass::unknown);    // diagonal: 2 passes
  EXPECT_EQ(smoothed.classify(120, 100, 200), ColorClass::unknown);
}

TEST(ColorTableLearner, AmbiguousAndRareCellsStayUnknown) {
  ColorTableLearner learner;
  for (int i = 0; i < 5; ++i) learner.add(50, 50, 50, ColorClass::robot_red);
  for (int i = 0; i < 5; ++i) learner.add(50, 50, 50, ColorClass::background);
  for (int i = 0; i < 2; ++i) learner.add(200, 50, 50, ColorClass::robot_blue);
  learner.add(10, 10, 10, static_cast<ColorClass>(200));  // corrupt mask value: skipped
  EXPECT_EQ(learner.skippedPixels(), 1);
  ColorTableLearningParameters p;
  p.min_count = 3;
  p.smoothing_iterations = 3;
  const ColorTable table = learner.learn(p);
  EXPECT_EQ(table.classify(50, 50, 50), ColorClass::unknown);   // 50 % purity < 60 %
  EXPECT_EQ(table.classify(200, 50, 50), ColorClass::unknown);  // 2 samples < 3
  EXPECT_EQ(table.labelledCells(), 0);
}

TEST(ColorTable, SavesAndLoadsIdenticallyAndRejectsBadFiles) {
  cv::Mat bgr, classes;
  stripes(bgr, classes);
  ColorTableLearner learner;
  learner.addBgr(bgr, classes);
  const ColorTable table = learner.learn({});
  const auto dir = std::filesystem::temp_directory_path() /
                   ("cuefusion_color_table_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  table.save(dir / "map.bin");
  EXPECT_EQ(ColorTable::load(dir / "map.bin"), table);
  {
    std::ofstream out(dir / "bad.bin", std::ios::binary);
    out << "cuefusion-color-map 1 6\n" << std::string(100, '\0');
  }
  try {
    (void)ColorTable::load(dir / "bad.bin");
    FAIL() << "a truncated map must not load";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.bin"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  }
  EXPECT_THROW((void)ColorTable::load(dir / "missing.bin"), Error);
  std::filesystem::remove_all(dir);
}

TEST(ColorSegmenter, FindsRunsAndConnectedRegionsWithTheirBoxesAndCentroids) {
  ColorSegmentation seg;
  seg.labels = cv::Mat(20, 30, CV_8U, cv::Scalar(static_cast<int>(ColorClass::field_green)));
  const auto red = static_cast<int>(ColorClass::robot_red);
  const auto blue = static_cast<int>(ColorClass::robot_blue);
  // An L of red: a 4x6 bar at rows 2-5, cols 2-7 and a 6x2 leg at rows 6-11, cols 2-3.
  cv::rectangle(seg.labels, cv::Rect(2, 2, 6, 4), cv::Scalar(red), cv::FILLED);
  cv::rectangle(seg.labels, cv::Rect(2, 6, 2, 6), cv::Scalar(red), cv::FILLED);
  // A separate blue square touching the red bar only diagonally.
  cv::rectangle(seg.labels, cv::Rect(8, 6, 5, 5), cv::Scalar(blue), cv::FILLED);
  // A red speck below the minimum region size.
  seg.labels.at<std::uint8_t>(18, 28) = static_cast<std::uint8_t>(red);
  ColorSegmenterParameters p;
  p.min_region_pixels = 4;
  segmentLabels(p, seg);
  ASSERT_EQ(seg.regions.size(), 2u);
  const ColorRegion& l = seg.regions[0];
  EXPECT_EQ(l.color, ColorClass::robot_red);
  EXPECT_EQ(l.pixel_count, 24 + 12);
  EXPECT_EQ(l.x_min_px, 2);
  EXPECT_EQ(l.x_max_px, 7);
  EXPECT_EQ(l.y_min_px, 2);
  EXPECT_EQ(l.y_max_px, 11);
  // Centroid: (24 * (4.5, 3.5) + 12 * (2.5, 8.5)) / 36.
  EXPECT_NEAR(l.centroid_x_px, (24 * 4.5 + 12 * 2.5) / 36.0, 1e-12);
  EXPECT_NEAR(l.centroid_y_px, (24 * 3.5 + 12 * 8.5) / 36.0, 1e-12);
  const ColorRegion& b = seg.regions[1];
  EXPECT_EQ(b.color, ColorClass::robot_blue);
  EXPECT_EQ(b.pixel_count, 25);
  EXPECT_NEAR(b.centroid_x_px, 10.0, 1e-12);
  EXPECT_NEAR(b.centroid_y_px, 8.0, 1e-12);
  // Runs: 4 + 6 red rows, 5 blue rows, 1 speck (field green is not segmented).
  EXPECT_EQ(seg.runs.size(), 16u);
  int dropped = 0;
  for (const ColorRun& r : seg.runs) dropped += r.region < 0 ? 1 : 0;
  EXPECT_EQ(dropped, 1);
}

/// Labels of a robot standing `distance` m away at `bearing`, `half_width` m to each side of
/// its centre as the camera sees it (0.14: facing it): white body and red parts.
ColorSegmentation syntheticRobot(const Eigen::Isometry3d& t, const CameraInfo& info,
                                 double distance, double bearing, double half_width = 0.14) {
  ColorSegmentation seg;
  seg.labels =
      cv::Mat(info.height_px, info.width_px, CV_8U, cv::Scalar(int(ColorClass::field_green)));
  const Eigen::Vector2d g = distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d side = Eigen::Vector2d(-std::sin(bearing), std::cos(bearing));
  auto pixel = [&](double lateral, double z) {
    const Eigen::Vector2d p = g + lateral * side;
    return *projectToImage(t, info, {p.x(), p.y(), z});
  };
  const cv::Rect image_rect(0, 0, info.width_px, info.height_px);
  const Eigen::Vector2d top_left = pixel(half_width, 0.58);
  const Eigen::Vector2d bottom_right = pixel(-half_width, 0.0);
  const cv::Point tl(static_cast<int>(std::lround(top_left.x())),
                     static_cast<int>(std::lround(top_left.y())));
  const cv::Point br(static_cast<int>(std::lround(bottom_right.x())) - 1,
                     static_cast<int>(std::lround(bottom_right.y())) - 1);
  cv::rectangle(seg.labels, cv::Rect(tl, br + cv::Point(1, 1)) & image_rect,
                cv::Scalar(int(ColorClass::robot_white)), cv::FILLED);
  // Head band and chest in red.
  const int h = br.y - tl.y + 1;
  const int w = br.x - tl.x + 1;
  cv::rectangle(seg.labels, cv::Rect(tl.x + w / 3, tl.y + h / 20, w / 3, h / 12),
                cv::Scalar(int(ColorClass::robot_red)), cv::FILLED);
  cv::rectangle(seg.labels, cv::Rect(tl.x + w / 4, tl.y + h / 4, w / 2, h / 8),
                cv::Scalar(int(ColorClass::robot_red)), cv::FILLED);
  ColorSegmenterParameters p;
  segmentLabels(p, seg);
  seg.valid = true;
  return seg;
}

TEST(RobotColorDetector, DistanceFromKnownHeightAndBearingFromImagePosition) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.1);
  for (const auto& [d, b] : {std::pair{1.8, 0.0}, std::pair{2.5, 0.2}, std::pair{3.5, -0.25}}) {
    const ColorSegmentation seg = syntheticRobot(t, info, d, b);
    const auto robots = detectColorRobots({}, seg, t, info);
    ASSERT_EQ(robots.size(), 1u) << "at " << d << " m";
    // One pixel of rounding in the box height is about 1/span of the distance.
    EXPECT_NEAR(robots[0].distance_m, d, 0.04 * d) << "at " << d << " m";
    EXPECT_NEAR(robots[0].bearing_rad, b, 0.01) << "at " << d << " m";
  }
}

TEST(RobotColorDetector, ClippedRobotsTakeTheirDistanceFromTheVisibleEnd) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  // Looking down: at 1.8 m the head is above the image, the feet are visible.
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.3);
  ColorSegmentation seg = syntheticRobot(t, info, 1.8, 0.0);
  const auto robots = detectColorRobots({}, seg, t, info);
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_EQ(robots[0].y_px, 0);
  EXPECT_NEAR(robots[0].distance_m, 1.8, 0.03);
}

TEST(RobotColorDetector, ARobotCutOffAtTopBottomAndASideHasOnlyAnUpperBoundDistance) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  // Looking down as when walking: a robot 0.5 m away fills the image from top to bottom.
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.35);
  // Only a few rows of the synthetic robot's chest band are in view, so its white body lies
  // further below the coloured parts than the default search window reaches (a rendered robot
  // also shows its coloured shoulders and arms).
  RobotColorDetectorParameters near;
  near.white_search_factor = 30.0;
  {
    // Straight ahead its whole width is visible: the width gives an estimate.
    const auto robots = detectColorRobots(near, syntheticRobot(t, info, 0.5, 0.0), t, info);
    ASSERT_EQ(robots.size(), 1u);
    EXPECT_EQ(robots[0].y_px, 0);
    EXPECT_EQ(robots[0].y_px + robots[0].height_px, info.height_px);
    EXPECT_FALSE(robots[0].distance_is_upper_bound);
    EXPECT_NEAR(robots[0].distance_m, 0.5, 0.1);
  }
  {
    // Beside the view's centre it is cut off at the image's side: part of its width only.
    const auto robots = detectColorRobots(near, syntheticRobot(t, info, 0.5, 0.3), t, info);
    ASSERT_EQ(robots.size(), 1u);
    EXPECT_EQ(robots[0].x_px, 0);
    EXPECT_TRUE(robots[0].distance_is_upper_bound);
    EXPECT_GT(robots[0].distance_m, 0.5);
  }
  {
    // Far enough for its feet to be in the image: an estimate, not a bound.
    const auto robots = detectColorRobots(near, syntheticRobot(t, info, 1.5, 0.3), t, info);
    ASSERT_EQ(robots.size(), 1u);
    EXPECT_FALSE(robots[0].distance_is_upper_bound);
  }
}

TEST(RobotColorDetector, ANearRobotSeenNarrowIsNoFartherThanTheImageBottomsGroundPoint) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.35);
  RobotColorDetectorParameters near;
  near.white_search_factor = 30.0;  // as above: few chest rows in view
  // Turned sideways, 0.5 m ahead: 0.15 m of its width in view, so the width alone would put
  // it twice as far, where its feet would be in the image.
  const auto robots = detectColorRobots(near, syntheticRobot(t, info, 0.5, 0.0, 0.075), t, info);
  ASSERT_EQ(robots.size(), 1u);
  ASSERT_EQ(robots[0].y_px, 0);
  ASSERT_EQ(robots[0].y_px + robots[0].height_px, info.height_px);
  const double u = robots[0].x_px + 0.5 * (robots[0].width_px - 1);  // the box centre
  const auto bottom_edge = imageToPlane(t, info, {u, info.height_px - 0.5}, 0.0);
  ASSERT_TRUE(bottom_edge.has_value());
  const double feet_bound = bottom_edge->head<2>().norm();
  ASSERT_LT(feet_bound, near.robot_width_m / 0.15 * 0.5) << "the width estimate is beyond it";
  EXPECT_TRUE(robots[0].distance_is_upper_bound);
  EXPECT_NEAR(robots[0].distance_m, feet_bound, 1e-9);
  EXPECT_GE(robots[0].distance_m, 0.5);
}

TEST(RobotColorDetector, WhiteClutterJoinedToTheBodyDoesNotWidenTheBox) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.1);
  // White clutter (a wall, a line) joined to the robot's body, reaching four body widths to
  // its right: the region's centre is still within the body's search window.
  ColorSegmentation seg = syntheticRobot(t, info, 2.0, 0.0);
  const cv::Rect body = cv::boundingRect(seg.labels == int(ColorClass::robot_white));
  cv::rectangle(seg.labels, cv::Rect(body.x, body.y + body.height / 2, 5 * body.width, 8),
                cv::Scalar(int(ColorClass::robot_white)), cv::FILLED);
  seg.regions.clear();
  segmentLabels({}, seg);
  const auto robots = detectColorRobots({}, seg, t, info);
  ASSERT_EQ(robots.size(), 1u);
  // The box reaches at most the search window (the coloured parts' half width + 4 px beyond
  // the body here), not the clutter's end 4 body widths away.
  EXPECT_LE(robots[0].width_px, body.width + 8);
  EXPECT_NEAR(robots[0].bearing_rad, 0.0, 0.01);
  EXPECT_NEAR(robots[0].distance_m, 2.0, 0.08);
}

TEST(RobotColorDetector, BoxesThatDoNotFitOneRobotAreDroppedAndCounted) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.1);
  // Team-coloured clutter (a banner) joined to the chest makes the coloured group, and with
  // it the robot's box, 1.6 m wide at 2 m.
  ColorSegmentation seg = syntheticRobot(t, info, 2.0, 0.0);
  const cv::Rect body = cv::boundingRect(seg.labels == int(ColorClass::robot_white));
  const cv::Rect chest = cv::boundingRect(seg.labels == int(ColorClass::robot_red));
  cv::rectangle(seg.labels,
                cv::Rect(body.x - 2 * body.width, chest.y + chest.height - 8, 5 * body.width, 8),
                cv::Scalar(int(ColorClass::robot_red)), cv::FILLED);
  seg.regions.clear();
  segmentLabels({}, seg);
  long implausible = 0;
  EXPECT_TRUE(detectColorRobots({}, seg, t, info, &implausible).empty());
  EXPECT_EQ(implausible, 1);
  RobotColorDetectorParameters off;
  off.max_width_m = 0.0;
  const auto unchecked = detectColorRobots(off, seg, t, info);
  ASSERT_EQ(unchecked.size(), 1u);  // the width check dropped it
  EXPECT_GT(unchecked[0].width_px * unchecked[0].distance_m / info.fx_px, 1.0);
}

TEST(RobotColorDetector, ARobotCutOffByTheImageSideHasItsCentreHalfAWidthInFromItsVisibleEdge) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.1);
  // The synthetic robot is 0.28 m wide; its centre lies on the image's left edge, so only its
  // right half is in view and the visible box's centre is a quarter width inside it.
  const double half_fov = std::atan(0.5 * info.width_px / info.fx_px);
  for (const double d : {1.5, 2.5}) {
    const double bearing = half_fov;
    const ColorSegmentation seg = syntheticRobot(t, info, d, bearing);
    RobotColorDetectorParameters p;
    p.robot_mean_width_m = 0.28;
    const auto robots = detectColorRobots(p, seg, t, info);
    ASSERT_EQ(robots.size(), 1u) << "at " << d << " m";
    EXPECT_EQ(robots[0].x_px, 0);
    EXPECT_NEAR(robots[0].bearing_rad, bearing, 0.01) << "at " << d << " m";
    p.robot_mean_width_m = 0.0;  // the visible box's centre, as before
    const auto visible = detectColorRobots(p, seg, t, info);
    ASSERT_EQ(visible.size(), 1u);
    EXPECT_LT(visible[0].bearing_rad, bearing - 0.5 * 0.07 / d) << "at " << d << " m";
  }
}

TEST(RobotColorDetector, AHeadCutOffRobotWithoutItsLegsIsNoRobotFarAway) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  // A robot's upper body fills the image from the top edge to 12 rows below the
  // horizon, its legs hidden: the box's bottom is not the feet, and its ground distance would
  // put the robot about 20 m away, farther than the visible part allows.
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.1);
  const auto horizon = projectToImage(t, info, {1000.0, 0.0, 0.0});
  ASSERT_TRUE(horizon.has_value());
  const int cut = static_cast<int>(horizon->y()) + 12;
  ASSERT_GT(cut, 60) << "horizon row " << horizon->y();
  ColorSegmentation seg;
  seg.labels = cv::Mat(480, 640, CV_8U, cv::Scalar(int(ColorClass::field_green)));
  cv::rectangle(seg.labels, cv::Rect(290, 0, 60, cut), cv::Scalar(int(ColorClass::robot_white)),
                cv::FILLED);
  cv::rectangle(seg.labels, cv::Rect(300, 10, 40, 25), cv::Scalar(int(ColorClass::robot_red)),
                cv::FILLED);
  segmentLabels({}, seg);
  seg.valid = true;
  RobotColorDetectorParameters height_check;  // the width check off: this test is not about it
  height_check.max_width_m = 0.0;
  RobotColorDetectorParameters off = height_check;
  off.max_distance_disagreement = 0.0;
  const auto unchecked = detectColorRobots(off, seg, t, info);
  ASSERT_EQ(unchecked.size(), 1u);
  EXPECT_GT(unchecked[0].distance_m, 10.0);  // what the check prevents
  long implausible = 0;
  EXPECT_TRUE(detectColorRobots(height_check, seg, t, info, &implausible).empty());
  EXPECT_EQ(implausible, 1);
}

TEST(RobotColorDetector, ColouredPartsWithoutAWhiteBodyAreNoRobot) {
  const CameraInfo info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  const Eigen::Isometry3d t = cameraToRobot(HeadKinematics{}, 0.0, 0.3);
  ColorSegmentation seg;
  seg.labels = cv::Mat(480, 640, CV_8U, cv::Scalar(int(ColorClass::field_green)));
  cv::rectangle(seg.labels, cv::Rect(300, 200, 40, 30), cv::Scalar(int(ColorClass::robot_blue)),
                cv::FILLED);
  segmentLabels({}, seg);
  seg.valid = true;
  EXPECT_TRUE(detectColorRobots({}, seg, t, info).empty());
}

class ColorMapModuleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cv::Mat bgr, classes;
    stripes(bgr, classes);
    ColorTableLearner learner;
    learner.addBgr(bgr, classes);
    module.setTable(learner.learn({}));
    ColorMapParameters parameters;
    parameters.illumination.reference_field_bgr = {40, 140, 50};  // the stripes' field
    module.setParameters(parameters);
    info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
    matrix.camera_to_robot = cameraToRobot(HeadKinematics{}, 0.0, 0.3);
    matrix.valid = true;
    module.image.bind(image);
    module.camera_info.bind(info);
    module.camera_matrix.bind(matrix);
  }
  void run() {
    seg = {};
    percept = {};
    module.update(seg);
    module.update(percept);
  }
  ColorMap module;
  CameraImage image;
  CameraInfo info;
  CameraMatrix matrix;
  ColorSegmentation seg;
  ColorObstaclePercept percept;
};

TEST_F(ColorMapModuleTest, DegradedInputGivesAValidEmptyPerceptAndACounter) {
  run();  // no image at all
  EXPECT_FALSE(seg.valid);
  EXPECT_FALSE(percept.image_processed);
  EXPECT_TRUE(percept.obstacles.empty());
  image.bgr = cv::Mat(240, 320, CV_8UC3, cv::Scalar(40, 140, 50));  // wrong size
  run();
  EXPECT_FALSE(seg.valid);
  EXPECT_TRUE(percept.obstacles.empty());
  image.bgr = cv::Mat(480, 640, CV_8U, cv::Scalar(0));  // wrong type
  run();
  EXPECT_EQ(module.badImages(), 3);
  image.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 140, 50));
  matrix.valid = false;
  run();
  EXPECT_TRUE(seg.valid);
  EXPECT_FALSE(percept.image_processed);
  EXPECT_EQ(module.invalidCameraMatrices(), 1);
  EXPECT_EQ(module.badImages(), 3);
}

TEST_F(ColorMapModuleTest, SegmentsAndDetectsARobotOfKnownColours) {
  // A white robot body with a red chest on green, in the learned colours, drawn where a
  // 0.58 m tall robot 2.5 m ahead appears.
  matrix.camera_to_robot = cameraToRobot(HeadKinematics{}, 0.0, 0.1);
  const auto feet = projectToImage(matrix.camera_to_robot, info, {2.5, 0.0, 0.0});
  const auto head = projectToImage(matrix.camera_to_robot, info, {2.5, 0.0, 0.58});
  ASSERT_TRUE(feet && head);
  const int top = static_cast<int>(std::lround(head->y()));
  const int bottom = static_cast<int>(std::lround(feet->y()));
  ASSERT_GT(top, 1);
  ASSERT_LT(bottom, 478);
  image.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 140, 50));
  cv::rectangle(image.bgr, cv::Rect(300, top, 60, bottom - top), cv::Scalar(230, 230, 230),
                cv::FILLED);
  cv::rectangle(image.bgr, cv::Rect(310, top + 40, 40, 25), cv::Scalar(30, 30, 200), cv::FILLED);
  run();
  ASSERT_TRUE(seg.valid);
  EXPECT_EQ(seg.labels.at<std::uint8_t>(top + 50, 320),
            static_cast<std::uint8_t>(ColorClass::robot_red));
  ASSERT_TRUE(percept.image_processed);
  ASSERT_EQ(percept.obstacles.size(), 1u);
  const ImageObstacle& o = percept.obstacles[0];
  EXPECT_EQ(o.x_px, 300);
  EXPECT_EQ(o.y_px, top);
  EXPECT_EQ(o.width_px, 60);
  EXPECT_EQ(o.height_px, bottom - top);
  EXPECT_EQ(o.score, 40 * 25);
  // Both ends visible: the distance is the feet's on the ground (bottom edge of the last
  // row), which the known height confirms.
  const auto ground = imageToPlane(matrix.camera_to_robot, info, {329.5, bottom - 0.5}, 0.0);
  ASSERT_TRUE(ground.has_value());
  EXPECT_NEAR(o.distance_m, ground->head<2>().norm(), 1e-9);
  EXPECT_NEAR(o.distance_m, 2.5, 0.04);
  EXPECT_EQ(module.implausibleRobots(), 0);
}

}  // namespace
}  // namespace cuefusion

// On a Sim2D frame: the colour map learned from rendered class masks finds a robot placed
// at a known spot, with distance and bearing close to the truth.
#include "Sim2D/Camera/CameraRenderer.h"

namespace cuefusion {
namespace {

TEST(ColorMapOnSim2D, FindsARobotAtAKnownPlace) {
  sim2d::RenderScene scene;
  sim2d::RenderRobot self;
  self.id = 0;
  scene.robots.push_back(self);
  sim2d::RenderRobot other;
  other.id = 1;
  other.team = sim2d::TeamColor::red;
  other.pose = {{2.0, 0.3}, 3.0};  // facing the camera
  scene.robots.push_back(other);
  sim2d::CameraRenderer renderer(scene);
  sim2d::CameraView view;
  view.robot_id = 0;
  view.head_pitch_rad = 0.1;
  view.info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  // Learn the colours from class masks of other frames: the robot elsewhere, other noise.
  ColorTableLearner learner;
  for (const auto& [x, y] : {std::pair{1.5, -0.4}, std::pair{2.6, 0.5}, std::pair{1.2, 0.2}}) {
    sim2d::RenderScene training = scene;
    training.robots[1].pose = {{x, y}, 2.5};
    training.robots[1].team = x > 2 ? sim2d::TeamColor::blue : sim2d::TeamColor::red;
    const sim2d::RenderedFrame f = renderer.render(training, view, true, 11);
    learner.addBgr(f.bgr, f.class_mask);
  }
  const sim2d::RenderedFrame frame = renderer.render(scene, view, false, 3);

  ColorMap module;
  module.setTable(learner.learn({}));
  CameraImage image;
  image.bgr = frame.bgr;
  CameraMatrix matrix;
  matrix.camera_to_robot = cameraToRobot(view.kinematics, 0.0, 0.1);
  matrix.valid = true;
  module.image.bind(image);
  module.camera_info.bind(view.info);
  module.camera_matrix.bind(matrix);
  ColorSegmentation seg;
  ColorObstaclePercept percept;
  module.update(seg);
  module.update(percept);
  ASSERT_TRUE(percept.image_processed);
  ASSERT_EQ(percept.obstacles.size(), 1u);
  EXPECT_NEAR(percept.obstacles[0].distance_m, std::hypot(2.0, 0.3), 0.25);
  EXPECT_NEAR(percept.obstacles[0].bearing_rad, std::atan2(0.3, 2.0), 0.05);
}

}  // namespace
}  // namespace cuefusion
