#include "Modules/Perception/Color/RobotColorDetector.h"

#include <algorithm>
#include <numeric>
#include <optional>

#include "Framework/Math/CameraGeometry.h"

namespace cuefusion {
namespace {

struct Box {
  int x0, y0, x1, y1;  // inclusive
  [[nodiscard]] Box expanded(int d) const { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
  [[nodiscard]] bool overlaps(const Box& o) const {
    return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1;
  }
  void add(const Box& o) {
    x0 = std::min(x0, o.x0);
    y0 = std::min(y0, o.y0);
    x1 = std::max(x1, o.x1);
    y1 = std::max(y1, o.y1);
  }
  [[nodiscard]] int height() const { return y1 - y0 + 1; }
  [[nodiscard]] int width() const { return x1 - x0 + 1; }
};

Box boxOf(const ColorRegion& r) { return {r.x_min_px, r.y_min_px, r.x_max_px, r.y_max_px}; }

bool isTeamColor(ColorClass c) { return c == ColorClass::robot_red || c == ColorClass::robot_blue; }

int root(std::vector<int>& p, int i) {
  while (p[static_cast<std::size_t>(i)] != i) i = p[static_cast<std::size_t>(i)];
  return i;
}

/// Whether a candidate's box fits one robot of the known size at its distance (see
/// RobotColorDetectorParameters::max_distance_disagreement and max_width_m).
bool plausibleRobot(const RobotColorDetectorParameters& parameters, const Box& robot,
                    bool top_clipped, bool bottom_clipped, double distance_m,
                    const std::optional<double>& from_height,
                    const std::optional<double>& from_feet, const CameraInfo& info) {
  const double factor = parameters.max_distance_disagreement;
  if (factor > 0.0) {
    if (!top_clipped && !bottom_clipped) {
      if (!from_height || !from_feet) return false;
      const double ratio = *from_height / *from_feet;
      if (ratio > factor || ratio < 1.0 / factor) return false;
    } else if (top_clipped != bottom_clipped) {
      // The visible part taken as a whole robot is at least as far as the robot really is.
      if (!from_height || *from_height * factor < distance_m) return false;
    }
  }
  if (parameters.max_width_m > 0.0 && info.fx_px > 0.0 &&
      robot.width() * distance_m / info.fx_px > parameters.max_width_m)
    return false;
  return true;
}

}  // namespace

std::vector<ImageObstacle> detectColorRobots(const RobotColorDetectorParameters& parameters,
                                             const ColorSegmentation& segmentation,
                                             const Eigen::Isometry3d& camera_to_robot,
                                             const CameraInfo& info, long* implausible) {
  std::vector<ImageObstacle> robots;
  if (!segmentation.valid) return robots;
  std::vector<int> parts;
  for (std::size_t i = 0; i < segmentation.regions.size(); ++i) {
    const ColorRegion& r = segmentation.regions[i];
    if (isTeamColor(r.color) && r.pixel_count >= parameters.min_part_pixels)
      parts.push_back(static_cast<int>(i));
  }
  // Group parts of one colour that lie close together: they belong to one robot.
  std::vector<int> parent(parts.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < parts.size(); ++a)
    for (std::size_t b = a + 1; b < parts.size(); ++b) {
      const ColorRegion& ra = segmentation.regions[static_cast<std::size_t>(parts[a])];
      const ColorRegion& rb = segmentation.regions[static_cast<std::size_t>(parts[b])];
      if (ra.color != rb.color) continue;
      const int size =
          std::max({boxOf(ra).height(), boxOf(ra).width(), boxOf(rb).height(), boxOf(rb).width()});
      const int gap = std::max(parameters.min_group_gap_px,
                               static_cast<int>(parameters.group_gap_factor * size));
      if (boxOf(ra).expanded(gap).overlaps(boxOf(rb))) {
        const int x = root(parent, static_cast<int>(a));
        const int y = root(parent, static_cast<int>(b));
        parent[static_cast<std::size_t>(std::max(x, y))] = std::min(x, y);
      }
    }

  for (std::size_t g = 0; g < parts.size(); ++g) {
    if (root(parent, static_cast<int>(g)) != static_cast<int>(g)) continue;
    Box group = boxOf(segmentation.regions[static_cast<std::size_t>(parts[g])]);
    int colored = 0;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      if (root(parent, static_cast<int>(p)) != static_cast<int>(g)) continue;
      const ColorRegion& r = segmentation.regions[static_cast<std::size_t>(parts[p])];
      group.add(boxOf(r));
      colored += r.pixel_count;
    }
    if (colored < parameters.min_group_pixels) continue;
    // White body: robot-white regions whose centre lies in a window around and below the
    // coloured parts. They confirm the robot and extend its box to the feet.
    const int margin_x = group.width() / 2 + parameters.min_group_gap_px;
    const Box window{group.x0 - margin_x, group.y0 - group.height(), group.x1 + margin_x,
                     group.y1 + static_cast<int>(parameters.white_search_factor * group.height())};
    Box robot = group;
    int white = 0;
    for (const ColorRegion& r : segmentation.regions) {
      if (r.color != ColorClass::robot_white) continue;
      const int cx = static_cast<int>(r.centroid_x_px);
      const int cy = static_cast<int>(r.centroid_y_px);
      if (cx < window.x0 || cx > window.x1 || cy < window.y0 || cy > window.y1) continue;
      white += r.pixel_count;
      // Clutter joined to the body (a line, a wall) widens the box only up to the window.
      const Box b = boxOf(r);
      robot.add({std::max(b.x0, window.x0), b.y0, std::min(b.x1, window.x1), b.y1});
    }
    if (static_cast<double>(white) < parameters.min_white_ratio * colored) continue;

    ImageObstacle obstacle;
    obstacle.x_px = robot.x0;
    obstacle.y_px = robot.y0;
    obstacle.width_px = robot.width();
    obstacle.height_px = robot.height();
    obstacle.score = colored;
    const double u = 0.5 * (robot.x0 + robot.x1);
    const bool top_clipped = robot.y0 <= parameters.border_margin_px;
    const bool bottom_clipped =
        robot.y1 >= segmentation.height_px - 1 - parameters.border_margin_px;
    const bool left_clipped = robot.x0 <= parameters.border_margin_px;
    const bool right_clipped = robot.x1 >= segmentation.width_px - 1 - parameters.border_margin_px;
    const bool side_clipped = left_clipped || right_clipped;
    // Every estimate the visible ends allow: from the box height (both ends visible), the
    // feet on the ground (bottom visible), the top of the head at the robot's height (top
    // visible), and from the visible part's height taken as a whole robot (an upper bound of
    // the distance when an end is cut off).
    const std::optional<double> from_height = distanceFromHeight(
        camera_to_robot, info, u, robot.y0 - 0.5, robot.y1 + 0.5, parameters.robot_height_m);
    // Where the ray through the box's bottom edge meets the ground: the feet when the bottom
    // is visible; with the feet below the image, the robot is nearer than this.
    std::optional<double> bottom_edge_ground;
    if (auto ground = imageToPlane(camera_to_robot, info, {u, robot.y1 + 0.5}, 0.0))
      bottom_edge_ground = ground->head<2>().norm();
    const std::optional<double> from_feet = bottom_clipped ? std::nullopt : bottom_edge_ground;
    std::optional<double> from_head;
    if (!top_clipped)
      if (auto head =
              imageToPlane(camera_to_robot, info, {u, robot.y0 - 0.5}, parameters.robot_height_m))
        from_head = head->head<2>().norm();
    std::optional<double> distance;
    if (!top_clipped && !bottom_clipped) {
      // Both ends visible: the feet's ground distance is the sharper estimate (a box whose
      // top took in white clutter above the head shortens the height estimate); the height
      // estimate checks it (plausibleRobot).
      distance = from_feet ? from_feet : from_height;
    } else if (!bottom_clipped) {
      distance = from_feet;  // head cut off: the feet stand on the ground plane
    } else if (!top_clipped) {
      distance = from_head;  // feet cut off: the top of the head is at the robot's height
    }
    if (!distance) {
      const double f = info.fx_px > 0 ? info.fx_px : 1.0;
      distance = f * parameters.robot_width_m / std::max(1, robot.width());
      // Cut off at a side too, the visible width is only part of the robot: it is nearer.
      obstacle.distance_is_upper_bound = side_clipped;
      // A width estimate beyond the bottom edge's ground point saw only part of the robot's
      // width (turned sideways, an arm in shadow): that bound is all the image tells.
      if (bottom_edge_ground && *bottom_edge_ground < *distance) {
        distance = bottom_edge_ground;
        obstacle.distance_is_upper_bound = true;
      }
    }
    if (!plausibleRobot(parameters, robot, top_clipped, bottom_clipped, *distance, from_height,
                        from_feet, info)) {
      if (implausible) ++*implausible;
      continue;
    }
    obstacle.distance_m = *distance;
    // Cut off at one side, the box's centre lies inside the robot, towards the image: the
    // robot's centre is half its width in from the edge still visible.
    double centre_u = u;
    if (left_clipped != right_clipped && parameters.robot_mean_width_m > 0.0 && info.fx_px > 0.0) {
      const double width_px = info.fx_px * parameters.robot_mean_width_m / *distance;
      if (robot.width() < width_px)
        centre_u = left_clipped ? robot.x1 + 0.5 - 0.5 * width_px : robot.x0 - 0.5 + 0.5 * width_px;
    }
    obstacle.bearing_rad = bearingAtDistance(camera_to_robot, info,
                                             {centre_u, 0.5 * (robot.y0 + robot.y1)}, *distance);
    robots.push_back(obstacle);
  }
  std::sort(robots.begin(), robots.end(), [](const ImageObstacle& a, const ImageObstacle& b) {
    return a.distance_m < b.distance_m || (a.distance_m == b.distance_m && a.x_px < b.x_px);
  });
  return robots;
}

}  // namespace cuefusion
