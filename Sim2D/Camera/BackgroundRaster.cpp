#include "Sim2D/Camera/BackgroundRaster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "Representations/Perception/ColorClass.h"

namespace cuefusion::sim2d {

namespace {

/// One mip level ready for sampling.
struct Level {
  const std::uint8_t* data = nullptr;
  std::size_t step = 0;
  int cols = 0;
  int rows = 0;
  float per_m_x = 0;
  float per_m_y = 0;
};

Level level(const Texture& t, int k) {
  k = std::clamp(k, 0, static_cast<int>(t.levels.size()) - 1);
  const cv::Mat& m = t.levels[static_cast<std::size_t>(k)];
  return {m.data,
          m.step[0],
          m.cols,
          m.rows,
          t.texels_per_m_x[static_cast<std::size_t>(k)],
          t.texels_per_m_y[static_cast<std::size_t>(k)]};
}

/// The mip level whose texel matches a pixel footprint of `footprint_m`.
int levelFor(const Texture& t, double footprint_m) {
  if (!(footprint_m > t.texel_m)) return 0;
  return std::min(static_cast<int>(std::log2(footprint_m / t.texel_m)),
                  static_cast<int>(t.levels.size()) - 1);
}

/// Texel of a tiled level (power-of-two size) at plane coordinates in metres.
inline const std::uint8_t* tiled(const Level& l, float a_m, float b_m) {
  constexpr float kOffset = 1 << 20;  // keeps the integer conversion non-negative
  const int c = static_cast<int>(a_m * l.per_m_x + kOffset) & (l.cols - 1);
  const int r = static_cast<int>(b_m * l.per_m_y + kOffset) & (l.rows - 1);
  return l.data + static_cast<std::size_t>(r) * l.step + 3 * static_cast<std::size_t>(c);
}

/// Texel of a clamped level at (along, down) in metres from its top-left corner.
inline const std::uint8_t* clamped(const Level& l, float along_m, float down_m) {
  const int c = std::clamp(static_cast<int>(along_m * l.per_m_x), 0, l.cols - 1);
  const int r = std::clamp(static_cast<int>(down_m * l.per_m_y), 0, l.rows - 1);
  return l.data + static_cast<std::size_t>(r) * l.step + 3 * static_cast<std::size_t>(c);
}

/// The integer range [lo, hi] of u in [0, n) where |a + u * b| <= limit.
void restrict(double a, double b, double limit, int n, int& lo, int& hi) {
  if (b == 0.0) {
    if (std::abs(a) > limit) hi = lo - 1;
    return;
  }
  double u0 = (-limit - a) / b;
  double u1 = (limit - a) / b;
  if (u0 > u1) std::swap(u0, u1);
  lo = std::max(lo, static_cast<int>(std::ceil(std::max(u0, -1.0))));
  hi = std::min(hi, static_cast<int>(std::floor(std::min(u1, static_cast<double>(n)))));
}

}  // namespace

void rasterizeBackground(const Surroundings& room, const CameraProjector& camera, cv::Mat& bgr,
                         cv::Mat* class_mask) {
  const CameraInfo& info = camera.info();
  const int width = info.width_px;
  const Eigen::Matrix3d rotation = camera.cameraToField().linear();
  const Eigen::Vector3d origin = camera.cameraPosition();
  const float ox = static_cast<float>(origin.x());
  const float oy = static_cast<float>(origin.y());
  const float oz = static_cast<float>(origin.z());
  const float rx = static_cast<float>(room.room_half_m.x());
  const float ry = static_cast<float>(room.room_half_m.y());
  const float height = static_cast<float>(room.wall_height_m);
  const float kx = static_cast<float>(room.carpet_half_m.x());
  const float ky = static_cast<float>(room.carpet_half_m.y());
  const bool carpet = room.has_carpet;
  const Eigen::Vector3d step = rotation * Eigen::Vector3d(1.0 / info.fx_px, 0.0, 0.0);
  const float sx = static_cast<float>(step.x());
  const float sy = static_cast<float>(step.y());
  const float sz = static_cast<float>(step.z());
  const double focal = info.fx_px;
  constexpr float kInf = std::numeric_limits<float>::infinity();
  // Walls: +x, -x, +y, -y; "along" runs left to right as seen from inside the room. A wall
  // pixel's mip level: the largest k whose texel is still smaller than the pixel's footprint.
  std::array<std::array<Level, 8>, 4> wall_levels;
  for (std::size_t w = 0; w < 4; ++w) {
    for (int k = 0; k < 8; ++k)
      wall_levels[w][static_cast<std::size_t>(k)] = level(room.walls[w], k);
  }
  const int wall_levels_used = static_cast<int>(room.walls[0].levels.size());
  std::array<float, 8> wall_level_distance2{};  // squared distances where level k starts
  for (int k = 1; k < wall_levels_used; ++k) {
    const double d = focal * room.walls[0].texel_m * std::ldexp(1.0, k);
    wall_level_distance2[static_cast<std::size_t>(k)] = static_cast<float>(d * d);
  }
  const std::uint8_t field_label = static_cast<std::uint8_t>(ColorClass::field_green);
  const std::uint8_t background_label = static_cast<std::uint8_t>(ColorClass::background);

  for (int v = 0; v < info.height_px; ++v) {
    const Eigen::Vector3d start =
        rotation * Eigen::Vector3d(-info.cx_px / info.fx_px, (v - info.cy_px) / info.fy_px, 1.0);
    // The floor and ceiling mip level for this row, from the ray through its centre: the
    // footprint grows with distance and with the grazing angle.
    const Eigen::Vector3d mid = start + 0.5 * width * step;
    const double grazing = std::max(0.05, std::abs(mid.z()) / mid.norm());
    const double plane_t = mid.z() < 0
                               ? -origin.z() / mid.z()
                               : (room.wall_height_m - origin.z()) / std::max(1e-9, mid.z());
    const double footprint = plane_t * mid.norm() / focal / std::sqrt(grazing);
    const Level carpet_level = level(room.carpet, levelFor(room.carpet, footprint));
    const Level floor_level = level(room.floor, levelFor(room.floor, footprint));
    const Level ceiling_level = level(room.ceiling, levelFor(room.ceiling, footprint));
    std::uint8_t* out = bgr.ptr<std::uint8_t>(v);
    std::uint8_t* cls = class_mask ? class_mask->ptr<std::uint8_t>(v) : nullptr;

    auto put = [&](int u, const std::uint8_t* texel, std::uint8_t label) {
      std::uint8_t* pixel = out + 3 * static_cast<std::ptrdiff_t>(u);
      pixel[0] = texel[0];
      pixel[1] = texel[1];
      pixel[2] = texel[2];
      if (cls) cls[u] = label;
    };
    // A pixel whose ray leaves the room through a wall (the nearer of the x and y walls).
    auto wall = [&](int u, float dx, float dy, float dz, float tx, float ty) {
      const float t_wall = std::min(tx, ty);
      const float z = oz + t_wall * dz;
      std::size_t index;
      float along;
      if (tx <= ty) {
        const float y = oy + t_wall * dy;
        index = dx > 0 ? 0 : 1;
        along = dx > 0 ? ry - y : y + ry;
      } else {
        const float x = ox + t_wall * dx;
        index = dy > 0 ? 2 : 3;
        along = dy > 0 ? x + rx : rx - x;
      }
      const float distance2 = t_wall * t_wall * (dx * dx + dy * dy + dz * dz);
      int k = 0;
      while (k + 1 < wall_levels_used &&
             distance2 > wall_level_distance2[static_cast<std::size_t>(k) + 1]) {
        ++k;
      }
      put(u, clamped(wall_levels[index][static_cast<std::size_t>(k)], along, height - z),
          background_label);
    };
    auto wallT = [&](float dx, float dy, float& tx, float& ty) {
      tx = dx > 0 ? (rx - ox) / dx : (dx < 0 ? (-rx - ox) / dx : kInf);
      ty = dy > 0 ? (ry - oy) / dy : (dy < 0 ? (-ry - oy) / dy : kInf);
    };
    // Any pixel: the ray's first hit with the room box.
    auto generic = [&](int u) {
      const float dx = static_cast<float>(start.x()) + static_cast<float>(u) * sx;
      const float dy = static_cast<float>(start.y()) + static_cast<float>(u) * sy;
      const float dz = static_cast<float>(start.z()) + static_cast<float>(u) * sz;
      float tx, ty;
      wallT(dx, dy, tx, ty);
      const float t_wall = std::min(tx, ty);
      const float t_floor = dz < 0 ? -oz / dz : kInf;
      const float t_ceiling = dz > 0 ? (height - oz) / dz : kInf;
      if (t_floor <= t_wall) {
        const float x = ox + t_floor * dx;
        const float y = oy + t_floor * dy;
        if (carpet && std::abs(x) <= kx && std::abs(y) <= ky) {
          put(u, tiled(carpet_level, x, y), field_label);
        } else {
          put(u, tiled(floor_level, x, y), background_label);
        }
        return;
      }
      if (t_ceiling <= t_wall) {
        put(u, tiled(ceiling_level, ox + t_ceiling * dx, oy + t_ceiling * dy), background_label);
        return;
      }
      wall(u, dx, dy, dz, tx, ty);
    };
    // Without roll, a pixel outside the row's floor/ceiling range is known to be a wall.
    auto wallOnly = [&](int u) {
      const float dx = static_cast<float>(start.x()) + static_cast<float>(u) * sx;
      const float dy = static_cast<float>(start.y()) + static_cast<float>(u) * sy;
      float tx, ty;
      wallT(dx, dy, tx, ty);
      wall(u, dx, dy, static_cast<float>(start.z()), tx, ty);
    };

    if (sz != 0.0f || start.z() == 0.0) {
      for (int u = 0; u < width; ++u) generic(u);
      continue;
    }
    // No camera roll (head yaw and pitch only): the row is one line on the floor or ceiling,
    // so the plane hits are linear in u; walls only where that line leaves the room.
    const double t =
        start.z() < 0 ? -origin.z() / start.z() : (room.wall_height_m - origin.z()) / start.z();
    const double x0 = origin.x() + t * start.x();
    const double y0 = origin.y() + t * start.y();
    const double xs = t * step.x();
    const double ys = t * step.y();
    int room_lo = 0, room_hi = width - 1;
    restrict(x0, xs, room.room_half_m.x(), width, room_lo, room_hi);
    restrict(y0, ys, room.room_half_m.y(), width, room_lo, room_hi);
    if (room_lo > room_hi) {
      for (int u = 0; u < width; ++u) wallOnly(u);
      continue;
    }
    for (int u = 0; u < room_lo; ++u) wallOnly(u);
    for (int u = room_hi + 1; u < width; ++u) wallOnly(u);
    auto span = [&](int lo, int hi, const Level& l, std::uint8_t label) {
      float x = static_cast<float>(x0 + lo * xs);
      float y = static_cast<float>(y0 + lo * ys);
      const float fxs = static_cast<float>(xs);
      const float fys = static_cast<float>(ys);
      for (int u = lo; u <= hi; ++u, x += fxs, y += fys) {
        const std::uint8_t* texel = tiled(l, x, y);
        std::uint8_t* pixel = out + 3 * static_cast<std::ptrdiff_t>(u);
        pixel[0] = texel[0];
        pixel[1] = texel[1];
        pixel[2] = texel[2];
      }
      if (cls && hi >= lo) std::fill(cls + lo, cls + hi + 1, label);
    };
    if (start.z() > 0) {
      span(room_lo, room_hi, ceiling_level, background_label);
      continue;
    }
    int carpet_lo = room_lo, carpet_hi = room_hi;
    if (carpet) {
      restrict(x0, xs, room.carpet_half_m.x(), width, carpet_lo, carpet_hi);
      restrict(y0, ys, room.carpet_half_m.y(), width, carpet_lo, carpet_hi);
    } else {
      carpet_hi = carpet_lo - 1;
    }
    if (carpet_lo > carpet_hi) {
      span(room_lo, room_hi, floor_level, background_label);
      continue;
    }
    span(room_lo, carpet_lo - 1, floor_level, background_label);
    span(carpet_lo, carpet_hi, carpet_level, field_label);
    span(carpet_hi + 1, room_hi, floor_level, background_label);
  }
}

}  // namespace cuefusion::sim2d
