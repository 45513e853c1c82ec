#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "Modules/Perception/Features/Mser.h"
#include "Tests/Perception/FeatureTestImages.h"

namespace cuefusion::features {
namespace {

/// Blobs of random grey levels on smooth noise: many nested and separate extremal regions.
cv::Mat blobImage(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  cv::Mat image(240, 320, CV_8UC1);
  cv::setRNGSeed(static_cast<int>(seed));
  cv::randn(image, 120, 30);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 3);
  for (int i = 0; i < 30; ++i)
    cv::ellipse(image, cv::Point(test::uniformInt(rng, 0, 319), test::uniformInt(rng, 0, 239)),
                cv::Size(test::uniformInt(rng, 4, 30), test::uniformInt(rng, 4, 20)),
                test::uniformInt(rng, 0, 179), 0, 360, cv::Scalar(test::uniformInt(rng, 0, 255)),
                -1);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1);
  return image;
}

struct Reference {
  double x, y;
  int area;
};

std::vector<Reference> opencvRegions(const cv::Mat& image, const MserParameters& p) {
  auto mser = cv::MSER::create(p.delta, p.min_area, p.max_area, p.max_variation);
  std::vector<std::vector<cv::Point>> regions;
  std::vector<cv::Rect> boxes;
  mser->detectRegions(image, regions, boxes);
  std::vector<Reference> out;
  for (const auto& region : regions) {
    double sx = 0, sy = 0;
    for (const cv::Point& p : region) {
      sx += p.x;
      sy += p.y;
    }
    out.push_back({sx / region.size(), sy / region.size(), static_cast<int>(region.size())});
  }
  return out;
}

// Same regions as cv::MSER (same delta, areas and max variation; min_diversity off because
// OpenCV ignores it on grey images). OpenCV's grey MSER never visits the image's outermost
// one-pixel frame (it overwrites it with its padding: a disc touching the border loses that
// chord), so ours runs on the image without that frame and its coordinates are shifted back.
// Then both build the same component tree: areas must be equal and centres agree to 0.01 px
// (only summation order differs). Every region of each set must be found in the other.
TEST(MserTest, FindsTheSameRegionsAsOpenCv) {
  MserParameters p;
  p.min_diversity = 0.0;
  MserDetector ours(p);
  int total = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const cv::Mat image = blobImage(seed);
    const auto reference = opencvRegions(image, p);
    auto regions = ours.detect(image(cv::Rect(1, 1, image.cols - 2, image.rows - 2)).clone());
    for (MserRegion& region : regions) {
      region.x += 1.0;
      region.y += 1.0;
    }
    ASSERT_GT(reference.size(), 20u) << "seed " << seed;
    auto same = [](const MserRegion& a, const Reference& b) {
      return std::abs(a.x - b.x) < 0.01 && std::abs(a.y - b.y) < 0.01 && a.area == b.area;
    };
    for (const Reference& r : reference)
      EXPECT_TRUE(std::any_of(regions.begin(), regions.end(),
                              [&](const MserRegion& m) { return same(m, r); }))
          << "seed " << seed << ": OpenCV region at (" << r.x << ", " << r.y << ") area " << r.area
          << " missing";
    for (const MserRegion& m : regions)
      EXPECT_TRUE(std::any_of(reference.begin(), reference.end(),
                              [&](const Reference& r) { return same(m, r); }))
          << "seed " << seed << ": extra region at (" << m.x << ", " << m.y << ") area " << m.area;
    EXPECT_EQ(regions.size(), reference.size());
    total += static_cast<int>(regions.size());
  }
  EXPECT_GT(total, 100);
}

TEST(MserTest, FilledEllipseGivesItsAxesAndOrientation) {
  // A filled ellipse with semi-axes A, B has coordinate variances A^2/4 and B^2/4 along its
  // axes, so the 1-sigma semi-axes are A/2 and B/2.
  for (const bool dark : {true, false}) {
    cv::Mat image(240, 320, CV_8UC1, cv::Scalar(dark ? 200 : 50));
    cv::ellipse(image, cv::Point(160, 120), cv::Size(60, 24), 30.0, 0, 360,
                cv::Scalar(dark ? 40 : 210), -1);
    MserDetector detector;
    const auto regions = detector.detect(image);
    ASSERT_FALSE(regions.empty());
    const auto it = std::max_element(regions.begin(), regions.end(),
                                     [](const auto& a, const auto& b) { return a.area < b.area; });
    const int drawn = cv::countNonZero(dark ? image < 128 : image > 128);
    EXPECT_EQ(it->area, drawn);
    EXPECT_EQ(it->bright, !dark);
    EXPECT_NEAR(it->x, 160.0, 0.1);
    EXPECT_NEAR(it->y, 120.0, 0.1);
    EXPECT_NEAR(it->a, 30.0, 0.4);
    EXPECT_NEAR(it->b, 12.0, 0.3);
    EXPECT_NEAR(it->c, 30.0 * std::numbers::pi / 180.0, 0.01);
  }
}

TEST(MserTest, PolarityOptionsSelectDarkOrBrightRegions) {
  cv::Mat image(120, 160, CV_8UC1, cv::Scalar(128));
  cv::circle(image, cv::Point(40, 60), 15, cv::Scalar(20), -1);    // dark on bright
  cv::circle(image, cv::Point(120, 60), 15, cv::Scalar(240), -1);  // bright on dark
  MserParameters dark_only;
  dark_only.bright_on_dark = false;
  for (const auto& r : MserDetector(dark_only).detect(image)) {
    EXPECT_FALSE(r.bright);
    EXPECT_LT(r.x, 80);
  }
  MserParameters bright_only;
  bright_only.dark_on_bright = false;
  const auto bright = MserDetector(bright_only).detect(image);
  ASSERT_FALSE(bright.empty());
  for (const auto& r : bright) {
    EXPECT_TRUE(r.bright);
    EXPECT_GT(r.x, 80);
  }
}

TEST(MserTest, MinDiversityRemovesNestedNearDuplicates) {
  // A dark disc (r = 30) inside a slightly larger grey disc (r = 32): two perfectly stable
  // nested regions whose areas differ by 12 %; min_diversity 0.3 keeps only one of them.
  cv::Mat image(200, 200, CV_8UC1, cv::Scalar(250));
  cv::circle(image, cv::Point(100, 100), 32, cv::Scalar(90), -1);
  cv::circle(image, cv::Point(100, 100), 30, cv::Scalar(20), -1);
  MserParameters p;
  p.bright_on_dark = false;
  p.min_diversity = 0.0;
  const auto all = MserDetector(p).detect(image);
  p.min_diversity = 0.3;
  const auto diverse = MserDetector(p).detect(image);
  ASSERT_EQ(all.size(), 2u);
  ASSERT_EQ(diverse.size(), 1u);
  EXPECT_LT(diverse.size(), all.size());
  for (std::size_t i = 0; i < diverse.size(); ++i)
    for (std::size_t j = 0; j < diverse.size(); ++j) {
      if (i == j || diverse[i].area >= diverse[j].area) continue;
      const double d = std::hypot(diverse[i].x - diverse[j].x, diverse[i].y - diverse[j].y);
      if (d < 1.0 && diverse[i].bright == diverse[j].bright) {
        EXPECT_GE(1.0 - double(diverse[i].area) / diverse[j].area, 0.3 - 1e-9);
      }
    }
}

TEST(MserTest, BadInputGivesNoRegions) {
  MserDetector detector;
  EXPECT_TRUE(detector.detect(cv::Mat()).empty());
  EXPECT_TRUE(detector.detect(cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3))).empty());
  EXPECT_TRUE(detector.detect(cv::Mat(1, 10, CV_8UC1, cv::Scalar(1))).empty());
  // A flat image has one extremal region, the whole image (reported, as OpenCV does).
  const auto flat = detector.detect(cv::Mat(50, 50, CV_8UC1, cv::Scalar(7)));
  ASSERT_LE(flat.size(), 2u);
  for (const auto& r : flat) EXPECT_EQ(r.area, 2500);
}

TEST(MserTest, DeterministicAndReusable) {
  MserDetector detector;
  const cv::Mat a = blobImage(7);
  const cv::Mat b = blobImage(8);
  const auto first = detector.detect(a);
  detector.detect(b);
  const auto again = detector.detect(a);
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].x, again[i].x);
    EXPECT_EQ(first[i].area, again[i].area);
  }
}

}  // namespace
}  // namespace cuefusion::features
