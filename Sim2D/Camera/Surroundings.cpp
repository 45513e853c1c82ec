#include "Sim2D/Camera/Surroundings.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "Sim2D/Camera/FieldGeometry.h"
#include "Sim2D/Camera/WallPainter.h"

namespace cuefusion::sim2d {

namespace {

constexpr double kTexel_m = 0.01;

/// Smooth, tileable noise in [-1, 1]: random values on a coarse grid, wrapped and upsampled.
cv::Mat tileableNoise(std::mt19937_64& rng, int size, int cells) {
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  cv::Mat coarse(cells, cells, CV_32F);
  for (int r = 0; r < cells; ++r) {
    for (int c = 0; c < cells; ++c) coarse.at<float>(r, c) = uniform(rng);
  }
  cv::Mat tiled;
  cv::repeat(coarse, 3, 3, tiled);
  cv::Mat big;
  cv::resize(tiled, big, cv::Size(3 * size, 3 * size), 0, 0, cv::INTER_CUBIC);
  return big(cv::Rect(size, size, size, size)).clone();
}

/// A tileable surface: base colour modulated by noise octaves (amplitudes in grey levels).
cv::Mat noisySurface(std::mt19937_64& rng, int size, const cv::Vec3f& base,
                     const std::vector<std::pair<int, float>>& octaves, float grain) {
  cv::Mat shade(size, size, CV_32F, cv::Scalar(0));
  for (const auto& [cells, amplitude] : octaves) {
    shade += tileableNoise(rng, size, cells) * amplitude;
  }
  std::normal_distribution<float> fine(0.0f, grain);
  cv::Mat out(size, size, CV_8UC3);
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) {
      const float d = shade.at<float>(r, c) + fine(rng);
      cv::Vec3b& px = out.at<cv::Vec3b>(r, c);
      for (int k = 0; k < 3; ++k) {
        px[k] = cv::saturate_cast<std::uint8_t>(base[k] + d * (0.4f + base[k] / 255.0f));
      }
    }
  }
  return out;
}

cv::Mat carpetTile(std::mt19937_64& rng) {
  // Artificial turf: mid green, large soft patches, a faint tuft grain.
  return noisySurface(rng, 512, {48, 138, 58}, {{4, 10.0f}, {16, 6.0f}, {64, 4.0f}}, 5.0f);
}

cv::Mat hallFloorTile(std::mt19937_64& rng) {
  // Wooden sports floor: planks along x with their own brightness, grain along the plank.
  cv::Mat tile = noisySurface(rng, 512, {92, 150, 190}, {{8, 8.0f}, {64, 5.0f}}, 3.0f);
  std::uniform_real_distribution<float> plank(-14.0f, 14.0f);
  for (int r0 = 0; r0 < 512; r0 += 8) {  // 8 cm planks
    cv::Mat planks = tile.rowRange(r0, r0 + 8);
    planks += cv::Scalar::all(plank(rng));
    cv::Mat joint = tile.row(r0);
    joint -= cv::Scalar::all(30);
  }
  return tile;
}

cv::Mat officeFloorTile(std::mt19937_64& rng) {
  // Carpet tiles of 50 cm, each slightly different, with visible joints.
  cv::Mat tile = noisySurface(rng, 512, {112, 108, 104}, {{16, 6.0f}, {128, 5.0f}}, 8.0f);
  std::uniform_real_distribution<float> shade(-12.0f, 12.0f);
  for (int r0 = 0; r0 < 512; r0 += 64) {
    for (int c0 = 0; c0 < 512; c0 += 64) {
      cv::Mat cell = tile(cv::Rect(c0, r0, 64, 64));
      cell += cv::Scalar::all(shade(rng));
      cv::rectangle(tile, cv::Rect(c0, r0, 64, 64), cv::Scalar(96, 93, 90), 1);
    }
  }
  return tile;
}

cv::Mat ceilingTile(std::mt19937_64& rng, bool office) {
  // Acoustic panels with a lamp in every other cell (2 cm texels: 2.56 m period).
  cv::Mat tile = noisySurface(rng, 128, {214, 216, 218}, {{8, 4.0f}}, 3.0f);
  const int cell = office ? 32 : 64;
  for (int r0 = 0; r0 < 128; r0 += cell) {
    for (int c0 = 0; c0 < 128; c0 += cell) {
      cv::rectangle(tile, cv::Rect(c0, r0, cell, cell), cv::Scalar(170, 172, 175), 1);
      if (((r0 + c0) / cell) % 2 == 0) {
        const int m = cell / 4;
        cv::rectangle(tile, cv::Rect(c0 + m, r0 + m, cell - 2 * m, cell / 3),
                      cv::Scalar(255, 255, 252), cv::FILLED);
      }
    }
  }
  return tile;
}

}  // namespace

bool Surroundings::matches(const RenderScene& scene) const {
  const Eigen::Vector2d field_half(0.5 * scene.field.length_m, 0.5 * scene.field.width_m);
  return style_ == scene.background_style && seed_ == scene.background_seed &&
         draw_field_ == scene.draw_field && margin_m_ == scene.room_margin_m &&
         wall_height_m == scene.wall_height_m && field_half_m_ == field_half &&
         border_m_ == scene.field.border_m;
}

Surroundings Surroundings::generate(const RenderScene& scene) {
  Surroundings s;
  s.style_ = scene.background_style;
  s.seed_ = scene.background_seed;
  s.draw_field_ = scene.draw_field;
  s.margin_m_ = scene.room_margin_m;
  s.field_half_m_ = Eigen::Vector2d(0.5 * scene.field.length_m, 0.5 * scene.field.width_m);
  s.border_m_ = scene.field.border_m;
  s.has_carpet = scene.draw_field;
  s.carpet_half_m = carpetHalfExtents(scene.field);
  const Eigen::Vector2d inner = scene.draw_field ? s.carpet_half_m : s.field_half_m_;
  s.room_half_m = inner + Eigen::Vector2d::Constant(std::max(0.1, scene.room_margin_m));
  s.wall_height_m = std::max(0.5, scene.wall_height_m);

  const bool office = scene.background_style == 1;
  std::mt19937_64 rng(scene.background_seed * 0x9E3779B97F4A7C15ull + 0x5157);
  s.carpet.build(carpetTile(rng), kTexel_m, true);
  s.floor.build(office ? officeFloorTile(rng) : hallFloorTile(rng), kTexel_m, true);
  s.ceiling.build(ceilingTile(rng, office), 0.02, true);
  const int rows = static_cast<int>(std::ceil(s.wall_height_m / kTexel_m));
  for (int w = 0; w < 4; ++w) {
    const double length = 2.0 * (w < 2 ? s.room_half_m.y() : s.room_half_m.x());
    const int cols = static_cast<int>(std::ceil(length / kTexel_m));
    WallPainter painter(cols, rows, kTexel_m, rng());
    s.walls[static_cast<std::size_t>(w)].build(office ? painter.office() : painter.hall(), kTexel_m,
                                               false);
  }
  return s;
}

}  // namespace cuefusion::sim2d
