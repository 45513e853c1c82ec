#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "Framework/Error.h"
#include "Modules/Perception/Features/MserSiftExtractor.h"

namespace cuefusion::features {
namespace {

/// The keypoint of the largest region of an image with one dark filled ellipse.
struct EllipseCase {
  double semi_major_px, semi_minor_px, angle_deg;
};

cv::Mat ellipseImage(const EllipseCase& e) {
  cv::Mat image(300, 400, CV_8UC1, cv::Scalar(210));
  cv::ellipse(image, cv::Point(200, 150),
              cv::Size(static_cast<int>(e.semi_major_px), static_cast<int>(e.semi_minor_px)),
              e.angle_deg, 0, 360, cv::Scalar(30), -1);
  return image;
}

const cv::KeyPoint& largest(const FeatureSet& features, const std::vector<MserRegion>& regions) {
  int best = 0;
  for (int i = 1; i < features.size(); ++i)
    if (regions[features.keypoints[i].class_id].area >
        regions[features.keypoints[best].class_id].area)
      best = i;
  return features.keypoints[best];
}

TEST(FeatureKeypointTest, SigmaFromBothOptionsOnKnownEllipses) {
  // A filled ellipse with semi-axes A, B has 1-sigma axes a = A/2, b = B/2.
  for (const EllipseCase e :
       {EllipseCase{40, 16, 0}, EllipseCase{50, 30, 60}, EllipseCase{24, 24, 0}}) {
    const double a = e.semi_major_px / 2, b = e.semi_minor_px / 2;
    for (const std::string option : {"k_sqrt", "max_axis"}) {
      MserSiftParameters p;
      p.sigma_option = option;
      p.k = 1.3;
      p.max_sigma_px = 1000;
      MserSiftExtractor extractor(p);
      const FeatureSet features = extractor.extract(ellipseImage(e));
      ASSERT_GT(features.size(), 0);
      const cv::KeyPoint& keypoint = largest(features, extractor.lastRegions());
      const MserRegion& region = extractor.lastRegions()[keypoint.class_id];
      EXPECT_NEAR(region.a, a, 0.03 * a + 0.2);
      EXPECT_NEAR(region.b, b, 0.03 * b + 0.2);
      if (e.semi_major_px != e.semi_minor_px) {
        EXPECT_NEAR(
            std::remainder(region.c - e.angle_deg * std::numbers::pi / 180, std::numbers::pi), 0.0,
            0.02);
      }
      const double expected = option == "k_sqrt" ? 1.3 * std::sqrt(a * a + b * b) : std::max(a, b);
      // OpenCV's convention, used throughout: KeyPoint.size = 2 sigma.
      EXPECT_NEAR(keypoint.size / 2.0, expected, 0.03 * expected) << option;
      EXPECT_NEAR(sigmaOfRegion(region, parseSigmaOption(option), 1.3), keypoint.size / 2.0,
                  1e-5 * expected);  // KeyPoint stores float
      EXPECT_FLOAT_EQ(keypoint.pt.x, static_cast<float>(region.x));
    }
  }
}

TEST(FeatureKeypointTest, SqrtOptionNeedsNoEigenvalues) {
  MserRegion region;
  region.cxx = 90.0;
  region.cxy = 30.0;
  region.cyy = 40.0;
  ellipseFromCovariance(region);
  EXPECT_NEAR(region.a * region.a + region.b * region.b, 130.0, 1e-9);
  EXPECT_NEAR(sigmaOfRegion(region, SigmaOption::k_sqrt, 2.0), 2.0 * std::sqrt(130.0), 1e-12);
  // max(a, b): the larger eigenvalue of [[90, 30], [30, 40]] is 65 + sqrt(25^2 + 30^2).
  EXPECT_NEAR(sigmaOfRegion(region, SigmaOption::max_axis, 2.0),
              std::sqrt(65.0 + std::sqrt(625.0 + 900.0)), 1e-12);
}

TEST(FeatureKeypointTest, OrientationFollowsTheGradient) {
  // A step edge across the keypoint: the gradient points from dark to bright, so the
  // dominant orientation is the direction of the bright side.
  for (const double angle_deg : {0.0, 45.0, 100.0, 200.0, 300.0}) {
    cv::Mat image(200, 200, CV_8UC1);
    const double t = angle_deg * std::numbers::pi / 180;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 200; ++x)
        image.at<std::uint8_t>(y, x) =
            ((x - 100) * std::cos(t) + (y - 100) * std::sin(t)) > 0 ? 200 : 50;
    cv::GaussianBlur(image, image, cv::Size(0, 0), 2.0);
    ScaleSpace space;
    space.build(image);
    PatchSift sift;
    std::vector<float> angles;
    sift.orientations(space, 100.f, 100.f, 4.f, 0, angles);
    ASSERT_FALSE(angles.empty());
    // Within half a histogram bin (5 degrees): gradients are binned to the nearest bin.
    EXPECT_NEAR(std::remainder(angles.front() - t, 2 * std::numbers::pi), 0.0,
                std::numbers::pi / 36)
        << angle_deg;
  }
}

TEST(FeatureKeypointTest, InvalidOptionsAreClearErrors) {
  MserSiftParameters p;
  p.sigma_option = "sqrt";
  EXPECT_THROW({ MserSiftExtractor e(p); }, Error);
  p.sigma_option = "k_sqrt";
  p.k = 0.0;
  EXPECT_THROW({ MserSiftExtractor e(p); }, Error);
}

TEST(FeatureKeypointTest, BadImagesGiveNoFeatures) {
  MserSiftExtractor extractor;
  EXPECT_EQ(extractor.extract(cv::Mat()).size(), 0);
  EXPECT_EQ(extractor.extract(cv::Mat(100, 100, CV_32F, cv::Scalar(1))).size(), 0);
}

}  // namespace
}  // namespace cuefusion::features
