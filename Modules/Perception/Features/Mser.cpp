#include "Modules/Perception/Features/Mser.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

namespace cuefusion::features {

namespace {
constexpr std::uint8_t kDone = 5;  // state of processed and border pixels
constexpr int kSentinelLevel = 256;

/// Lowest non-empty grey-level bucket at or above `from`, or -1: a 256-bit occupancy mask.
struct BucketMask {
  std::array<std::uint64_t, 4> bits{};
  void set(int level) { bits[level >> 6] |= std::uint64_t{1} << (level & 63); }
  void clear(int level) { bits[level >> 6] &= ~(std::uint64_t{1} << (level & 63)); }
  [[nodiscard]] int lowestFrom(int from) const {
    for (int word = from >> 6; word < 4; ++word) {
      std::uint64_t w = bits[word];
      if (word == (from >> 6)) w &= ~std::uint64_t{0} << (from & 63);
      if (w != 0) return (word << 6) + std::countr_zero(w);
    }
    return -1;
  }
};
}  // namespace

void ellipseFromCovariance(MserRegion& region) {
  const double half_trace = 0.5 * (region.cxx + region.cyy);
  const double half_diff = 0.5 * (region.cxx - region.cyy);
  const double root = std::sqrt(half_diff * half_diff + region.cxy * region.cxy);
  region.a = std::sqrt(std::max(0.0, half_trace + root));
  region.b = std::sqrt(std::max(0.0, half_trace - root));
  region.c = 0.5 * std::atan2(2.0 * region.cxy, region.cxx - region.cyy);
}

std::vector<MserRegion> MserDetector::detect(const cv::Mat& grey) {
  std::vector<MserRegion> regions;
  if (grey.empty() || grey.type() != CV_8UC1 || grey.cols < 2 || grey.rows < 2) return regions;
  width_ = grey.cols;
  height_ = grey.rows;
  shift_ = std::bit_width(static_cast<unsigned>(width_ + 1));
  const int stride = 1 << shift_;
  const std::size_t padded = static_cast<std::size_t>(stride) * (height_ + 2);
  grey_.assign(padded, 0);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
    std::copy(row, row + width_, grey_.begin() + (static_cast<std::size_t>(y + 1) << shift_) + 1);
  }
  if (params_.dark_on_bright) {
    buildTree();
    selectRegions(false, regions);
  }
  if (params_.bright_on_dark) {
    for (int y = 1; y <= height_; ++y) {
      std::uint8_t* row = grey_.data() + (static_cast<std::size_t>(y) << shift_);
      for (int x = 1; x <= width_; ++x) row[x] = static_cast<std::uint8_t>(255 - row[x]);
    }
    buildTree();
    selectRegions(true, regions);
  }
  return regions;
}

void MserDetector::emit(Component& component) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({component.n, component.sx, component.sy, component.sxx, component.sxy,
                    component.syy, component.level, -1, component.first_child, -1,
                    component.largest_child});
  for (int child = component.first_child; child >= 0; child = nodes_[child].next_sibling)
    nodes_[child].parent = index;
  component.first_child = index;
  component.largest_child = index;
}

void MserDetector::buildTree() {
  const int stride = 1 << shift_;
  // One 16-bit cell per pixel: grey level in the low byte, flood-fill state in the high byte,
  // so a neighbour test touches one cache line instead of two.
  cells_.assign(grey_.size(), static_cast<std::uint16_t>(kDone << 8));
  std::array<std::int32_t, 257> histogram{};
  for (int y = 1; y <= height_; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) << shift_;
    for (int x = 1; x <= width_; ++x) {
      const std::uint8_t value = grey_[row + x];
      cells_[row + x] = value;
      ++histogram[value];
    }
  }
  // Each pixel sits in its own level's bucket at most once at a time: histogram-sized buckets.
  std::array<std::int32_t, 257> bucket_begin{};
  for (int level = 0; level < 256; ++level)
    bucket_begin[level + 1] = bucket_begin[level] + histogram[level];
  std::array<std::int32_t, 256> bucket_top{};
  std::copy(bucket_begin.begin(), bucket_begin.end() - 1, bucket_top.begin());
  heap_.resize(static_cast<std::size_t>(width_) * height_);
  std::int32_t* heap = heap_.data();
  BucketMask mask;
  nodes_.clear();
  nodes_.reserve(static_cast<std::size_t>(width_) * height_ / 4);
  stack_.clear();
  stack_.push_back({0, 0, 0, 0, 0, 0, kSentinelLevel, -1, -1});

  const std::array<int, 4> offsets{1, stride, -1, -stride};
  std::uint16_t* cells = cells_.data();
  auto push = [&](int pixel, int level) {
    heap[bucket_top[level]++] = pixel;
    mask.set(level);
  };

  int current = stride + 1;
  int level = cells[current] & 0xff;
  cells[current] = static_cast<std::uint16_t>(level | (1 << 8));
  stack_.push_back({0, 0, 0, 0, 0, 0, level, -1, -1});
  std::int64_t n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;  // top of stack, in registers
  auto flush = [&](Component& top) {
    top.n += n;
    top.sx += sx;
    top.sy += sy;
    top.sxx += sxx;
    top.sxy += sxy;
    top.syy += syy;
    n = sx = sy = sxx = sxy = syy = 0;
  };
  for (;;) {
    int edge = (cells[current] >> 8) - 1;
    while (edge < 4) {
      const int neighbour = current + offsets[edge];
      ++edge;
      const std::uint16_t cell = cells[neighbour];
      if (cell >> 8) continue;
      cells[neighbour] = static_cast<std::uint16_t>(cell | (1 << 8));
      const int neighbour_level = cell;
      if (neighbour_level >= level) {
        push(neighbour, neighbour_level);
      } else {
        // Descend: the current pixel waits on the boundary with its remaining edges.
        cells[current] = static_cast<std::uint16_t>(level | ((edge + 1) << 8));
        push(current, level);
        flush(stack_.back());
        current = neighbour;
        level = neighbour_level;
        stack_.push_back({0, 0, 0, 0, 0, 0, level, -1, -1});
        edge = 0;
      }
    }
    cells[current] = static_cast<std::uint16_t>(level | (kDone << 8));
    {
      const std::int64_t x = (current & (stride - 1)) - 1;
      const std::int64_t y = (current >> shift_) - 1;
      ++n;
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      syy += y * y;
    }
    // Fast path: more boundary pixels at the current level (flat areas) need no mask scan.
    if (bucket_top[level] > bucket_begin[level] + 1) {
      current = heap[--bucket_top[level]];
      continue;
    }
    const int next_level = mask.lowestFrom(level);
    if (next_level < 0) break;
    current = heap[--bucket_top[next_level]];
    if (bucket_top[next_level] == bucket_begin[next_level]) mask.clear(next_level);
    if (next_level == level) continue;
    flush(stack_.back());
    // Raise the top component to next_level, merging the components it reaches.
    for (;;) {
      Component& top = stack_.back();
      emit(top);
      Component& second = stack_[stack_.size() - 2];
      if (next_level < second.level) {
        top.level = next_level;
        break;
      }
      second.n += top.n;
      second.sx += top.sx;
      second.sy += top.sy;
      second.sxx += top.sxx;
      second.sxy += top.sxy;
      second.syy += top.syy;
      const int merged = top.first_child;
      nodes_[merged].next_sibling = second.first_child;
      second.first_child = merged;
      if (second.largest_child < 0 || nodes_[merged].n > nodes_[second.largest_child].n)
        second.largest_child = merged;
      stack_.pop_back();
      if (next_level == stack_.back().level) break;
    }
    level = next_level;
  }
  flush(stack_.back());
  emit(stack_.back());  // the root: the whole image
}

void MserDetector::selectRegions(bool bright, std::vector<MserRegion>& out) {
  const int count = static_cast<int>(nodes_.size());
  constexpr float kUnset = std::numeric_limits<float>::infinity();
  variation_.assign(count, kUnset);
  const int delta = params_.delta;
  for (int i = 0; i < count; ++i) {
    const Node& node = nodes_[i];
    if (node.n < params_.min_area) continue;
    int upper = i;
    while (nodes_[upper].parent >= 0 && nodes_[nodes_[upper].parent].level <= node.level + delta)
      upper = nodes_[upper].parent;
    int lower = i;
    while (nodes_[lower].largest_child >= 0 &&
           nodes_[nodes_[lower].largest_child].level >= node.level - delta)
      lower = nodes_[lower].largest_child;
    variation_[i] =
        static_cast<float>(nodes_[upper].n - nodes_[lower].n) / static_cast<float>(node.n);
  }
  selected_.assign(count, 0);
  for (int i = 0; i < count; ++i) {
    const Node& node = nodes_[i];
    const float var = variation_[i];
    if (node.n < params_.min_area || node.n > params_.max_area || var > params_.max_variation)
      continue;
    bool minimum = true;
    for (int child = node.first_child; child >= 0 && minimum; child = nodes_[child].next_sibling)
      if (var > variation_[child]) minimum = false;
    if (minimum && var > 0.f && node.parent >= 0 && var >= variation_[node.parent]) minimum = false;
    selected_[i] = minimum ? 1 : 0;
  }
  if (params_.min_diversity > 0.0) {
    // Children come before parents in node order: compare each region with the nearest
    // selected ancestor whose area is within min_diversity and keep the more stable one.
    const double keep_fraction = 1.0 - params_.min_diversity;
    for (int i = 0; i < count; ++i) {
      if (!selected_[i]) continue;
      const double limit = static_cast<double>(nodes_[i].n) / keep_fraction;
      for (int a = nodes_[i].parent; a >= 0 && static_cast<double>(nodes_[a].n) < limit;
           a = nodes_[a].parent) {
        if (!selected_[a]) continue;
        if (variation_[i] < variation_[a])
          selected_[a] = 0;
        else
          selected_[i] = 0;
        break;
      }
    }
  }
  for (int i = 0; i < count; ++i) {
    if (!selected_[i]) continue;
    const Node& node = nodes_[i];
    const double n = static_cast<double>(node.n);
    MserRegion region;
    region.x = static_cast<double>(node.sx) / n;
    region.y = static_cast<double>(node.sy) / n;
    region.cxx = static_cast<double>(node.sxx) / n - region.x * region.x;
    region.cxy = static_cast<double>(node.sxy) / n - region.x * region.y;
    region.cyy = static_cast<double>(node.syy) / n - region.y * region.y;
    ellipseFromCovariance(region);
    region.area = static_cast<int>(node.n);
    region.level = bright ? 255 - node.level : node.level;
    region.variation = variation_[i];
    region.bright = bright;
    out.push_back(region);
  }
}

}  // namespace cuefusion::features
