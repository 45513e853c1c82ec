#pragma once
// Paints the content of one room wall into a texture: a sports hall (padding, windows, doors,
// banners, scoreboard, spectators) or an office (shelves with books, whiteboards, doors,
// windows, posters, plants, people). Enough varied gradient structure that feature detectors
// find background features, and some red and blue that is not a robot.

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>

namespace cuefusion::sim2d {

/// Procedural wall texture; coordinates in metres along the wall (x, from its left end as
/// seen from inside) and up (z, from the floor).
class WallPainter {
 public:
  WallPainter(int cols, int rows, double texel_m, std::uint64_t seed);

  cv::Mat hall();
  cv::Mat office();

 private:
  [[nodiscard]] cv::Point px(double x_m, double z_m) const;
  [[nodiscard]] cv::Rect rect(double x0, double z0, double x1, double z1) const;
  void fill(double x0, double z0, double x1, double z1, const cv::Scalar& color);
  void frame(double x0, double z0, double x1, double z1, const cv::Scalar& color, double width_m);
  cv::Scalar randomColor(int min_level, int max_level);
  double uniform(double a, double b);
  int uniformInt(int a, int b);

  void background(const cv::Scalar& base, double noise);
  void door(double x);
  void window(double x0, double x1, double z0, double z1);
  void poster(double x0, double z0, double w, double h);
  void textLines(double x0, double z0, double x1, double z1, const cv::Scalar& color);
  void person(double x);
  void shelf(double x0, double w);
  void whiteboard(double x0, double w);
  void plant(double x);
  void radiator(double x0, double w);
  void scoreboard(double x0, double z0);
  void clock(double x, double z);

  int cols_, rows_;
  double texel_m_;
  double length_m_, height_m_;
  std::mt19937_64 rng_;
  cv::Mat image_;
};

}  // namespace cuefusion::sim2d
