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
  db.add(cluster(rng, 20, 200.f, 60.f), FeatureLabel::obstacle);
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
  std::filesystem::remove(file);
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
