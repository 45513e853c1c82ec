#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>

#include "Modules/Perception/Features/PatchSift.h"
#include "Tests/Perception/FeatureTestImages.h"

namespace cuefusion::features {
namespace {

/// Random blobs: texture whose descriptors differ from place to place.
cv::Mat texture(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(128));
  for (int i = 0; i < 900; ++i)
    cv::ellipse(image, cv::Point(test::uniformInt(rng, 0, 639), test::uniformInt(rng, 0, 479)),
                cv::Size(test::uniformInt(rng, 2, 9), test::uniformInt(rng, 2, 9)),
                test::uniformInt(rng, 0, 179), 0, 360, cv::Scalar(test::uniformInt(rng, 0, 255)),
                -1);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.0);
  return image;
}

struct Described {
  std::vector<float> descriptor;
  float angle;
};

Described describe(const cv::Mat& image, cv::Point2f p, float sigma) {
  ScaleSpace space;
  space.build(image);
  PatchSift sift;
  std::vector<float> angles;
  sift.orientations(space, p.x, p.y, sigma, 1, angles);
  Described d{std::vector<float>(128), angles.empty() ? 0.f : angles.front()};
  sift.describe(space, p.x, p.y, sigma, d.angle, d.descriptor.data());
  return d;
}

double distance(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

// Each keypoint of a textured image, described again after the image is rotated by 40
// degrees and scaled by 1.5 about its centre (keypoint moved and sigma scaled accordingly,
// orientation recomputed), has its own original descriptor as nearest neighbour among all
// 40 originals (the others are the distractors), and its orientation turned by the rotation.
TEST(FeatureDescriptorTest, RotatedAndScaledPatchMatchesItself) {
  const cv::Mat image = texture(11);
  const double rotation_deg = 40.0, scale = 1.5;
  const cv::Point2f centre(320.f, 240.f);
  const cv::Mat warp = cv::getRotationMatrix2D(centre, rotation_deg, scale);
  cv::Mat warped;
  cv::warpAffine(image, warped, warp, image.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);

  std::mt19937_64 rng(5);
  std::vector<cv::Point2f> points;
  std::vector<Described> originals;
  const float sigma = 4.f;
  for (int i = 0; i < 40; ++i) {
    // Near the centre so the scaled, rotated window stays inside the warped image.
    const cv::Point2f p(static_cast<float>(test::uniformInt(rng, 250, 390)),
                        static_cast<float>(test::uniformInt(rng, 190, 290)));
    points.push_back(p);
    originals.push_back(describe(image, p, sigma));
  }
  int matched = 0;
  std::vector<double> turn_errors;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point2f& p = points[i];
    const cv::Point2f q(static_cast<float>(warp.at<double>(0, 0) * p.x +
                                           warp.at<double>(0, 1) * p.y + warp.at<double>(0, 2)),
                        static_cast<float>(warp.at<double>(1, 0) * p.x +
                                           warp.at<double>(1, 1) * p.y + warp.at<double>(1, 2)));
    const Described moved = describe(warped, q, sigma * static_cast<float>(scale));
    std::size_t best = 0;
    for (std::size_t j = 1; j < originals.size(); ++j)
      if (distance(moved.descriptor, originals[j].descriptor) <
          distance(moved.descriptor, originals[best].descriptor))
        best = j;
    if (best == i) ++matched;
    // getRotationMatrix2D turns counter-clockwise on screen: -40 degrees in image axes.
    const double turn =
        std::remainder(moved.angle - originals[i].angle + rotation_deg * std::numbers::pi / 180,
                       2 * std::numbers::pi);
    turn_errors.push_back(std::abs(turn));
  }
  // Random points (not detected keypoints) can have two similar histogram peaks, so single
  // orientations may swap; the typical one must follow the rotation.
  std::nth_element(turn_errors.begin(), turn_errors.begin() + turn_errors.size() / 2,
                   turn_errors.end());
  EXPECT_LT(turn_errors[turn_errors.size() / 2], 0.1);
  // A few keypoints sit on flat texture whose orientation is ambiguous; nearly all match.
  EXPECT_GE(matched, 36) << matched << " of 40";
}

TEST(FeatureDescriptorTest, DescriptorIsNormalisedLikeOpenCv) {
  const cv::Mat image = texture(3);
  const Described d = describe(image, {300.f, 200.f}, 5.f);
  double norm = 0;
  for (const float v : d.descriptor) {
    EXPECT_GE(v, 0.f);
    EXPECT_LE(v, 255.f);
    EXPECT_EQ(v, std::floor(v));  // integral, as OpenCV's uint8-saturated values
    norm += v * v;
  }
  // Unit norm scaled by 512 before saturation (clipping at 0.2 keeps every value <= ~0.2*512).
  EXPECT_NEAR(std::sqrt(norm), 512.0, 512.0 * 0.02);
}

TEST(FeatureDescriptorTest, FlatImageGivesNoOrientation) {
  ScaleSpace space;
  space.build(cv::Mat(100, 100, CV_8UC1, cv::Scalar(90)));
  PatchSift sift;
  std::vector<float> angles;
  sift.orientations(space, 50.f, 50.f, 3.f, 0, angles);
  EXPECT_TRUE(angles.empty());
}

}  // namespace
}  // namespace cuefusion::features
