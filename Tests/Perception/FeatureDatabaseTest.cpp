#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "Framework/Error.h"
#include "Modules/Perception/Features/DescriptorDatabase.h"
#include "Modules/Perception/Features/FeatureGrouping.h"

namespace cuefusion::features {
namespace {

/// n integral descriptors around a class centre (0..255 values, like SIFT's).
cv::Mat cluster(std::mt19937_64& rng, int n, float centre, float spread) {
  cv::Mat rows(n, 128, CV_32F);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 128; ++k) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      const float base = (k % 2 == 0) == (centre > 100.f) ? centre : 255.f - centre;
      rows.at<float>(i, k) =
          std::clamp(std::round(base + spread * static_cast<float>(u - 0.5)), 0.f, 255.f);
    }
  return rows;
}

std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::path(CUEFUSION_TEST_BINARY_DIR) / ("feature_db_test_" + name);
}

TEST(FeatureDatabaseTest, NearestNeighbourSeparatesTwoClasses) {
  std::mt19937_64 rng(1);
  DescriptorDatabase db;
  db.add(cluster(rng, 50, 200.f, 60.f), FeatureLabel::obstacle);
  db.add(cluster(rng, 80, 40.f, 60.f), FeatureLabel::background);
  EXPECT_EQ(db.count(FeatureLabel::obstacle), 50);
  EXPECT_EQ(db.count(FeatureLabel::background), 80);
  cv::Mat queries = cluster(rng, 30, 200.f, 60.f);
  queries.push_back(cluster(rng, 30, 40.f, 60.f));
  std::vector<FeatureLabel> labels;
  std::vector<float> distances;
  db.classify(queries, labels, &distances);
  ASSERT_EQ(labels.size(), 60u);
  for (int i = 0; i < 60; ++i) {
    EXPECT_EQ(labels[i], i < 30 ? FeatureLabel::obstacle : FeatureLabel::background) << i;
    EXPECT_GT(distances[i], 0.f);
  }
  // A database row queried against itself is its own nearest neighbour at distance 0.
  db.classify(db.descriptors().rowRange(0, 5), labels, &distances);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(distances[i], 0.f);
}

TEST(FeatureDatabaseTest, EmptyDatabaseLabelsEverythingBackground) {
  DescriptorDatabase db;
  std::mt19937_64 rng(2);
  std::vector<FeatureLabel> labels;
  db.classify(cluster(rng, 4, 200.f, 10.f), labels);
  ASSERT_EQ(labels.size(), 4u);
  for (const auto label : labels) EXPECT_EQ(label, FeatureLabel::background);
}

TEST(FeatureDatabaseTest, RemovesNearDuplicatesKeepsDistinctOnes) {
  std::mt19937_64 rng(3);
  // 40 distinct descriptors (wide spread) and a near copy (+-1 on a few values) of each of
  // the first 10: the copies are far closer to their originals than to anything else.
  cv::Mat distinct = cluster(rng, 40, 128.f, 250.f);
  cv::Mat copies = distinct.rowRange(0, 10).clone();
  for (int i = 0; i < 10; ++i)
    for (int k = 0; k < 128; k += 16)
      copies.at<float>(i, k) = std::clamp(copies.at<float>(i, k) + 1.f, 0.f, 255.f);
  DescriptorDatabase db;
  db.add(distinct, FeatureLabel::obstacle);
  db.add(copies, FeatureLabel::obstacle);
  db.add(distinct.rowRange(0, 3), FeatureLabel::background);  // exact duplicates, other class
  db.add(distinct.rowRange(0, 3), FeatureLabel::background);
  EXPECT_EQ(db.removeNearDuplicates(0.5), 10 + 3);
  EXPECT_EQ(db.count(FeatureLabel::obstacle), 40);
  EXPECT_EQ(db.count(FeatureLabel::background), 3);
  // The kept obstacle rows are exactly the 40 originals, in order.
  int row = 0;
  for (int i = 0; i < db.size(); ++i) {
    if (db.labels()[i] != FeatureLabel::obstacle) continue;
    EXPECT_EQ(cv::norm(db.descriptors().row(i), distinct.row(row), cv::NORM_L2), 0.0) << row;
    ++row;
  }
  // Removing again finds nothing more.
  EXPECT_EQ(db.removeNearDuplicates(0.5), 0);
}

TEST(FeatureDatabaseTest, SaveAndLoadRoundTrip) {
  std::mt19937_64 rng(4);
  DescriptorDatabase db;
  db.kind = "mser_sift";
  db.extractor_yaml = "k: 1.3";
  db.match_threshold = 7;
  db.calibration = {2.5, 1.5, 0.1, 1.2, 9};
  db.rule = {0.8, 250.0, 0.25, 1.4};
  std::vector<FeatureVote> votes(20);
  votes[3] = {0.5f, 4.0f, 9.0f, 3.0f};
  db.add(cluster(rng, 20, 200.f, 60.f), FeatureLabel::obstacle, &votes);
  db.add(cluster(rng, 30, 40.f, 60.f), FeatureLabel::background);
  const auto file = tempFile("roundtrip.bin");
  db.save(file);
  const DescriptorDatabase loaded = DescriptorDatabase::load(file);
  EXPECT_EQ(loaded.kind, "mser_sift");
  EXPECT_EQ(loaded.extractor_yaml, "k: 1.3");
  EXPECT_EQ(loaded.match_threshold, 7);
  EXPECT_EQ(loaded.calibration.height_ratio, 2.5);
  EXPECT_EQ(loaded.calibration.bottom_offset, 1.2);
  EXPECT_EQ(loaded.calibration.samples, 9);
  ASSERT_EQ(loaded.size(), 50);
  EXPECT_EQ(loaded.labels(), db.labels());
  EXPECT_EQ(cv::norm(loaded.descriptors(), db.descriptors(), cv::NORM_INF), 0.0);
  EXPECT_EQ(loaded.rule.ratio, 0.8);
  EXPECT_EQ(loaded.rule.max_distance, 250.0);
  EXPECT_EQ(loaded.rule.vote_tolerance, 0.25);
  EXPECT_EQ(loaded.rule.max_distance_disagreement, 1.4);
  ASSERT_EQ(loaded.votes().size(), 50u);
  EXPECT_TRUE(loaded.votes()[3].valid());
  EXPECT_EQ(loaded.votes()[3].dy, 4.0f);
  EXPECT_EQ(loaded.votes()[3].width, 3.0f);
  EXPECT_FALSE(loaded.votes()[4].valid());
  EXPECT_FALSE(loaded.votes()[30].valid());  // background rows have none
  std::filesystem::remove(file);
}

TEST(FeatureDatabaseTest, MatchRuleNeedsAMarginOverTheBackgroundAndALimit) {
  const MatchRule paper;  // plain nearest neighbour
  EXPECT_EQ(labelOf({100.f, 101.f, 0}, paper), FeatureLabel::obstacle);
  EXPECT_EQ(labelOf({101.f, 100.f, 0}, paper), FeatureLabel::background);
  const MatchRule margin{0.8, 0.0, 0.0, 0.0};
  EXPECT_EQ(labelOf({100.f, 101.f, 0}, margin), FeatureLabel::background);  // ambiguous
  EXPECT_EQ(labelOf({79.f, 100.f, 0}, margin), FeatureLabel::obstacle);
  const MatchRule limit{1.0, 90.0, 0.0, 0.0};
  EXPECT_EQ(labelOf({89.f, 200.f, 0}, limit), FeatureLabel::obstacle);
  EXPECT_EQ(labelOf({91.f, 200.f, 0}, limit), FeatureLabel::background);  // too far from all
  // classify() applies the database's rule: a query halfway between the classes is
  // obstacle under the plain rule only if nearer the obstacle, never with a margin.
  std::mt19937_64 rng(6);
  DescriptorDatabase db;
  cv::Mat obstacle = cluster(rng, 1, 200.f, 0.f), background = cluster(rng, 1, 40.f, 0.f);
  db.add(obstacle, FeatureLabel::obstacle);
  db.add(background, FeatureLabel::background);
  cv::Mat query = 0.52 * obstacle + 0.48 * background;
  std::vector<FeatureLabel> labels;
  db.classify(query, labels);
  EXPECT_EQ(labels[0], FeatureLabel::obstacle);
  db.rule = margin;
  db.classify(query, labels);
  EXPECT_EQ(labels[0], FeatureLabel::background);
  std::vector<NearestPair> nearest;
  db.nearest(query, nearest);
  EXPECT_EQ(nearest[0].obstacle_row, 0);
  EXPECT_LT(nearest[0].obstacle_distance, nearest[0].background_distance);
}

TEST(FeatureDatabaseTest, CorruptTruncatedOrMissingFilesAreClearErrors) {
  std::mt19937_64 rng(5);
  DescriptorDatabase db;
  db.kind = "mser_sift";
  db.add(cluster(rng, 5, 200.f, 60.f), FeatureLabel::obstacle);
  const auto file = tempFile("corrupt.bin");
  db.save(file);
  std::vector<char> bytes(std::filesystem::file_size(file));
  std::ifstream(file, std::ios::binary)
      .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  auto expectError = [&](const std::vector<char>& content, const std::string& needle) {
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(content.data(), static_cast<std::streamsize>(content.size()));
    try {
      DescriptorDatabase::load(file);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  std::vector<char> flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  expectError(flipped, "checksum");
  expectError(std::vector<char>(bytes.begin(), bytes.begin() + 6), "truncated");
  std::vector<char> wrong_magic = bytes;
  wrong_magic[0] = 'X';
  expectError(wrong_magic, "magic");
  std::filesystem::remove(file);
  EXPECT_THROW(DescriptorDatabase::load(tempFile("does_not_exist.bin")), Error);
}

TEST(FeatureGroupingTest, GroupsNearbyObstacleFeaturesAndCountsMatches) {
  std::vector<cv::KeyPoint> keypoints;
  std::vector<FeatureLabel> labels;
  auto add = [&](float x, float y, FeatureLabel label) {
    keypoints.emplace_back(x, y, 8.f);  // sigma 4
    labels.push_back(label);
  };
  for (int i = 0; i < 6; ++i) add(100.f + 10.f * i, 200.f + 5.f * (i % 2), FeatureLabel::obstacle);
  for (int i = 0; i < 3; ++i) add(500.f, 100.f + 12.f * i, FeatureLabel::obstacle);
  for (int i = 0; i < 5; ++i) add(300.f + 8.f * i, 300.f, FeatureLabel::background);
  GroupingParameters p;
  p.link_px = 16.0;
  p.link_factor = 1.0;
  const auto groups = groupObstacleFeatures(keypoints, labels, p);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].matches(), 6);
  EXPECT_EQ(groups[1].matches(), 3);
  EXPECT_NEAR(groups[0].box.x, 96.0, 1e-6);  // leftmost centre - sigma
  EXPECT_NEAR(groups[0].box.width, 58.0, 1e-6);
  EXPECT_EQ(obstacleMatchesIn(keypoints, labels, cv::Rect2d(90, 190, 100, 30)), 6);
  EXPECT_EQ(obstacleMatchesIn(keypoints, labels, cv::Rect2d(290, 290, 60, 20)), 0);
}

}  // namespace
}  // namespace cuefusion::features

// Votes: each member of a group votes with its nearest obstacle row's geometry (in units of
// its own keypoint size); the group's box is the median, so one wild vote does not move it.
#include "Modules/Perception/Features/FeatureObstacleDetector.h"

namespace cuefusion::features {
namespace {

TEST(FeatureVoteTest, GroupBoxIsTheMedianOfTheMembersVotes) {
  DescriptorDatabase db;
  std::mt19937_64 rng(7);
  // Rows 0 and 1: "I sit 2 sizes above the bottom, the box is 10 sizes high, 4 wide, centred
  // on me"; row 2: a wild vote.
  std::vector<FeatureVote> votes{
      {0.f, 2.f, 10.f, 4.f}, {0.f, 2.f, 10.f, 4.f}, {5.f, -9.f, 1.f, 1.f}};
  db.add(cluster(rng, 3, 200.f, 60.f), FeatureLabel::obstacle, &votes);
  std::vector<cv::KeyPoint> keypoints{
      {100.f, 200.f, 10.f}, {104.f, 210.f, 10.f}, {102.f, 205.f, 10.f}};
  std::vector<NearestPair> nearest{{1.f, 9.f, 0}, {1.f, 9.f, 1}, {1.f, 9.f, 2}};
  FeatureGroup group;
  group.members = {0, 1, 2};
  voteGroupBox(group, keypoints, nearest, db);
  EXPECT_EQ(group.votes, 3);
  EXPECT_NEAR(group.voted_box.height, 100.0, 1e-9);
  EXPECT_NEAR(group.voted_box.width, 40.0, 1e-9);
  EXPECT_NEAR(group.voted_box.y + group.voted_box.height, 220.0, 1e-9);       // 220, 230, 115
  EXPECT_NEAR(group.voted_box.x + 0.5 * group.voted_box.width, 104.0, 1e-9);  // 100, 104, 152
}

}  // namespace
}  // namespace cuefusion::features
