// Bootstrap-learning library: rendered sets, image-level scoring, CSV sets and window
// evaluation (small image counts: the full protocol runs in `cuefusion experiment`).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "Framework/Error.h"
#include "Modules/Perception/VisionLearning/LabelledCsv.h"
#include "Modules/Perception/VisionLearning/VisionBootstrap.h"
#include "Modules/Perception/VisionLearning/WindowEvaluation.h"

namespace cuefusion::vision {
namespace {

DatasetSpec tinySpec(std::uint64_t seed, int with, int without) {
  DatasetSpec spec;
  spec.with_obstacles = with;
  spec.without_obstacles = without;
  spec.seed = seed;
  spec.images_per_room = 3;
  spec.masks = true;
  return spec;
}

TEST(VisionDataset, RendersTheSameImagesForTheSameSeedWithTrueBoxes) {
  const auto a = renderDataset(tinySpec(5, 2, 2));
  const auto b = renderDataset(tinySpec(5, 2, 2));
  const auto c = renderDataset(tinySpec(6, 2, 2));
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(cv::norm(a[i].bgr, b[i].bgr, cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(a[i].robot_boxes, b[i].robot_boxes);
  }
  EXPECT_GT(cv::norm(a[0].bgr, c[0].bgr, cv::NORM_L1), 0.0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(a[static_cast<std::size_t>(i)].has_obstacle);
    ASSERT_FALSE(a[static_cast<std::size_t>(i)].target_boxes.empty());
    // The box holds robot pixels of the class mask.
    const cv::Rect box = a[static_cast<std::size_t>(i)].target_boxes[0];
    const cv::Mat mask = a[static_cast<std::size_t>(i)].class_mask(box);
    int robot = 0;
    for (int r = 0; r < mask.rows; ++r)
      for (int col = 0; col < mask.cols; ++col) {
        const auto k = static_cast<ColorClass>(mask.at<std::uint8_t>(r, col));
        robot += (k == ColorClass::robot_white || k == ColorClass::robot_red ||
                  k == ColorClass::robot_blue)
                     ? 1
                     : 0;
      }
    EXPECT_GT(robot, box.area() / 5);
  }
  for (std::size_t i = 2; i < 4; ++i) {
    EXPECT_FALSE(a[i].has_obstacle);
    EXPECT_TRUE(a[i].robot_boxes.empty());
  }
}

TEST(VisionDataset, KnownPlacesGiveCutAndOccludedRobotsTheirWholeBox) {
  DatasetSpec spec = tinySpec(1, 12, 0);
  spec.masks = false;
  spec.images_per_room = 4;
  const auto samples = renderDataset(spec);
  const auto plain = labelledImages(samples);
  const auto known = labelledImages(samples, true);
  ASSERT_EQ(known.size(), samples.size());
  int cut = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_TRUE(plain[i].full.empty()) << "no known places asked for";
    ASSERT_EQ(known[i].full.size(), samples[i].robots.size());
    for (std::size_t r = 0; r < samples[i].robots.size(); ++r) {
      const cv::Rect& b = samples[i].robot_boxes[r];
      const bool border = b.x <= 0 || b.y <= 0 || b.x + b.width >= samples[i].bgr.cols ||
                          b.y + b.height >= samples[i].bgr.rows;
      const cv::Rect2d& f = known[i].full[r];
      if (samples[i].robots[r].visible_fraction >= 0.95 && !border) {
        EXPECT_EQ(f.height, 0.0) << "a whole robot votes with its rendered box";
        continue;
      }
      ASSERT_GT(f.height, 0.0) << i << " " << r;
      ++cut;
      // The whole box holds the visible part (within a tenth of its height) and is at least
      // as tall as it.
      const double slack = 0.1 * f.height;
      EXPECT_LE(f.y, b.y + slack);
      EXPECT_GE(f.y + f.height, b.y + b.height - slack);
      EXPECT_GE(f.height, b.height - slack);
    }
  }
  EXPECT_GT(cut, 0) << "some training robots are cut or occluded";

  // splitFeatures: a feature on a box touching the border votes only with the whole box.
  features::FeatureSet set;
  set.keypoints = {cv::KeyPoint(20.f, 30.f, 10.f)};
  set.descriptors = cv::Mat::zeros(1, 128, CV_32F);
  const std::vector<cv::Rect> boxes{cv::Rect(0, 10, 40, 50)};
  const std::vector<cv::Rect2d> whole{cv::Rect2d(-20, 10, 80, 100)};
  cv::Mat obstacle, background;
  std::vector<features::FeatureVote> votes;
  features::splitFeatures(set, boxes, 8, obstacle, background, &votes, {640, 480});
  ASSERT_EQ(votes.size(), 1u);
  EXPECT_FALSE(votes[0].valid());
  features::splitFeatures(set, boxes, 8, obstacle, background, &votes, {640, 480}, nullptr, &whole);
  ASSERT_EQ(votes.size(), 1u);
  ASSERT_TRUE(votes[0].valid());
  EXPECT_FLOAT_EQ(votes[0].dy, (110.f - 30.f) / 10.f);
  EXPECT_FLOAT_EQ(votes[0].height, 10.f);
  EXPECT_FLOAT_EQ(votes[0].dx, (20.f - 20.f) / 10.f);
}

TEST(VisionEvaluation, ScoresImagesAtEveryThresholdFromOnePass) {
  VisionSample positive;
  positive.has_obstacle = true;
  positive.target_boxes = {cv::Rect(100, 100, 50, 120)};
  VisionSample negative;
  // A group on the robot and a larger one elsewhere.
  const std::vector<ObstacleGroup> groups = {{cv::Rect2d(300, 50, 40, 40), 9},
                                             {cv::Rect2d(105, 120, 30, 40), 6}};
  const ImageEvidence e = evidenceOf(groups, positive);
  EXPECT_EQ(e.target_matches, 6);
  EXPECT_EQ(e.any_matches, 9);
  const ImageEvidence n = evidenceOf({{cv::Rect2d(10, 10, 20, 20), 3}}, negative);
  EXPECT_FALSE(n.positive);
  EXPECT_EQ(n.any_matches, 3);
  const std::vector<ImageEvidence> all = {e, n};
  EXPECT_EQ(confusionAt(all, 3).true_positives, 1);
  EXPECT_EQ(confusionAt(all, 3).true_negatives, 0);  // 3 matches reach the threshold
  EXPECT_EQ(confusionAt(all, 4).true_negatives, 1);
  EXPECT_EQ(confusionAt(all, 7).true_positives, 0);
  EXPECT_EQ(bestThreshold(all), 4);  // 4..6 are perfect, the smallest wins
  EXPECT_DOUBLE_EQ(confusionAt(all, 4).accuracy(), 1.0);
}

TEST(VisionEvaluation, RandomDrawsAreDeterministicSubsetsWithoutRepeats) {
  const auto a = drawSubsets(300, 200, 10, 42);
  const auto b = drawSubsets(300, 200, 10, 42);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 10u);
  for (const auto& s : a) {
    ASSERT_EQ(s.size(), 200u);
    for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LT(s[i - 1], s[i]);
    EXPECT_GE(s.front(), 0);
    EXPECT_LT(s.back(), 300);
  }
  EXPECT_NE(a[0], a[1]);
  const Stat s = statOf({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
}

class CsvSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("cuefusion_vision_csv_test_" +
           std::to_string(::getpid()));  // ctest runs tests in parallel
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "images");
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  /// Writes rendered samples as PNGs and a CSV (robot boxes as label 0, plus a ball line).
  std::filesystem::path writeSet(const std::string& name, const std::vector<VisionSample>& set) {
    auto csv = dir / (name + ".csv");
    std::ofstream out(csv);
    out << "filename,label,x_min,y_min,x_max,y_max\n";
    for (std::size_t i = 0; i < set.size(); ++i) {
      const std::string file = "images/" + name + std::to_string(i) + ".png";
      cv::imwrite((dir / file).string(), set[i].bgr);
      for (const cv::Rect& b : set[i].robot_boxes)
        out << file << ",0," << b.x << "," << b.y << "," << b.br().x - 1 << "," << b.br().y - 1
            << "\n";
      out << file << ",1,5,5,15,15\n";  // another label: not a robot
    }
    return csv;
  }
  std::filesystem::path dir;
};

TEST_F(CsvSetTest, TrainsAndEvaluatesRobotAgainstNonRobotWindows) {
  const auto train = renderDataset(tinySpec(11, 3, 2));
  const auto test = renderDataset(tinySpec(12, 2, 1));
  const auto train_csv = readLabelledCsv(writeSet("train", train));
  const auto test_csv = readLabelledCsv(writeSet("test", test));
  ASSERT_EQ(train_csv.size(), 5u);
  ASSERT_EQ(test_csv.size(), 3u);
  EXPECT_EQ(train_csv[0].robots, train[0].robot_boxes);
  EXPECT_TRUE(train_csv[4].robots.empty());  // only the ball line
  SiftRecognizer recognizer = trainOnCsv(train_csv, mserParameters("k_sqrt", 1.3));
  EXPECT_GT(recognizer.database().count(features::FeatureLabel::obstacle), 0);
  EXPECT_GT(recognizer.database().count(features::FeatureLabel::background), 0);
  const WindowEvaluation r = evaluateWindows(recognizer, test_csv, 1);
  int robots = 0;
  for (const auto& s : test) robots += static_cast<int>(s.robot_boxes.size());
  EXPECT_EQ(r.n_pos, robots);
  EXPECT_EQ(r.n_neg + r.unplaced_negatives, robots);
  EXPECT_GE(r.true_positives, 0);
  EXPECT_LE(r.true_positives, r.n_pos);
  EXPECT_LE(r.true_negatives, r.n_neg);
  // Threshold 1 against a huge one: nothing is recognised, every negative rejected.
  const WindowEvaluation strict = evaluateWindows(recognizer, test_csv, 100000);
  EXPECT_EQ(strict.true_positives, 0);
  EXPECT_EQ(strict.true_negatives, strict.n_neg);
  EXPECT_GE(r.true_positives, strict.true_positives);
}

TEST_F(CsvSetTest, BadLinesNameTheFileAndLine) {
  const auto csv = dir / "bad.csv";
  {
    std::ofstream out(csv);
    out << "filename,label,x_min,y_min,x_max,y_max\n"
        << "a.png,0,1,2,30,40\n"
        << "b.png,0,1,two,30,40\n";
  }
  try {
    (void)readLabelledCsv(csv);
    FAIL() << "a non-numeric box must be rejected";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.csv:3"), std::string::npos) << what;
    EXPECT_NE(what.find("y_min"), std::string::npos) << what;
  }
  {
    std::ofstream out(csv);
    out << "a.png,0,1,2\n";
  }
  EXPECT_THROW((void)readLabelledCsv(csv), Error);
  {
    std::ofstream out(csv);
    out << "a.png,0,50,2,30,40\n";  // x_max < x_min
  }
  EXPECT_THROW((void)readLabelledCsv(csv), Error);
  EXPECT_THROW((void)readLabelledCsv(dir / "missing.csv"), Error);
}

TEST(WindowEvaluation, NegativeWindowsHaveTheBoxSizeAndAvoidEveryRobot) {
  const std::vector<cv::Rect> robots = {cv::Rect(100, 50, 60, 150), cv::Rect(400, 100, 40, 100)};
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const cv::Rect w = negativeWindow({640, 480}, robots, i);
    EXPECT_EQ(w.size(), robots[i].size());
    EXPECT_TRUE((w & cv::Rect(0, 0, 640, 480)) == w);
    for (const cv::Rect& r : robots) EXPECT_EQ((w & r).area(), 0);
  }
  // A robot filling the image leaves no room for a negative window.
  EXPECT_EQ(negativeWindow({64, 48}, {cv::Rect(0, 0, 64, 48)}, 0).area(), 0);
}

}  // namespace
}  // namespace cuefusion::vision
