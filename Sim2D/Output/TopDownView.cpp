#include "Sim2D/Output/TopDownView.h"

#include <numbers>
#include <opencv2/imgproc.hpp>

namespace cuefusion::sim2d {

namespace {

/// The picture's margin around the carpet.
constexpr double kMargin_m = 0.2;

cv::Point toPixel(const Eigen::Vector2d& half_m, double ppm, const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround((p.x() + half_m.x()) * ppm)),
          static_cast<int>(std::lround((half_m.y() - p.y()) * ppm))};
}

class Canvas {
 public:
  Canvas(const Eigen::Vector2d& half_m, double ppm)
      : half_(half_m + Eigen::Vector2d(kMargin_m, kMargin_m)),
        ppm_(ppm),
        image_(static_cast<int>(2 * half_.y() * ppm), static_cast<int>(2 * half_.x() * ppm),
               CV_8UC3, cv::Scalar(60, 60, 60)) {}
  [[nodiscard]] cv::Point px(const Eigen::Vector2d& p) const { return toPixel(half_, ppm_, p); }
  [[nodiscard]] int len(double m) const {
    return std::max(1, static_cast<int>(std::lround(m * ppm_)));
  }
  cv::Mat& image() { return image_; }

 private:
  Eigen::Vector2d half_;
  double ppm_;
  cv::Mat image_;
};

const cv::Scalar kWhite(255, 255, 255);

void drawField(Canvas& c, const FieldDimensions& f, const Eigen::Vector2d& carpet) {
  cv::rectangle(c.image(), c.px({-carpet.x(), carpet.y()}), c.px({carpet.x(), -carpet.y()}),
                cv::Scalar(40, 130, 40), cv::FILLED);
  const int w = c.len(f.line_width_m);
  const double hx = 0.5 * f.length_m;
  const double hy = 0.5 * f.width_m;
  cv::rectangle(c.image(), c.px({-hx, hy}), c.px({hx, -hy}), kWhite, w);
  cv::line(c.image(), c.px({0, hy}), c.px({0, -hy}), kWhite, w);
  cv::circle(c.image(), c.px({0, 0}), c.len(0.5 * f.center_circle_diameter_m), kWhite, w);
  for (double s : {1.0, -1.0}) {
    cv::rectangle(c.image(), c.px({s * hx, 0.5 * f.penalty_area_width_m}),
                  c.px({s * (hx - f.penalty_area_length_m), -0.5 * f.penalty_area_width_m}), kWhite,
                  w);
    cv::rectangle(c.image(), c.px({s * hx, 0.5 * f.goal_area_width_m}),
                  c.px({s * (hx - f.goal_area_length_m), -0.5 * f.goal_area_width_m}), kWhite, w);
    cv::circle(c.image(), c.px({s * (hx - f.penalty_mark_distance_m), 0}), w, kWhite, cv::FILLED);
  }
}

}  // namespace

cv::Point topDownPixel(const Simulator& sim, const Eigen::Vector2d& field_m, double pixels_per_m) {
  const Eigen::Vector2d half =
      sim.world().carpetHalfExtents_m() + Eigen::Vector2d(kMargin_m, kMargin_m);
  return toPixel(half, pixels_per_m, field_m);
}

cv::Mat drawTopDown(const Simulator& sim, double pixels_per_m) {
  const PhysicsWorld& world = sim.world();
  const auto& scenario = sim.scenario();
  Canvas c(world.carpetHalfExtents_m(), pixels_per_m);
  drawField(c, scenario.location.field, world.carpetHalfExtents_m());
  const Eigen::Vector2d carpet = world.carpetHalfExtents_m();
  cv::rectangle(c.image(), c.px({-carpet.x(), carpet.y()}), c.px({carpet.x(), -carpet.y()}),
                cv::Scalar(30, 30, 30), 3);
  for (const auto& net : world.nets())
    cv::line(c.image(), c.px(net.a_m), c.px(net.b_m), cv::Scalar(200, 200, 200), 2);
  for (const auto& post : world.posts())
    cv::circle(c.image(), c.px(post.centre_m), c.len(post.radius_m), kWhite, cv::FILLED);
  for (const auto& box : world.boxes()) {
    const cv::RotatedRect rect(c.px({box.pose[0], box.pose[1]}),
                               cv::Size2f(static_cast<float>(box.size_m[0] * pixels_per_m),
                                          static_cast<float>(box.size_m[1] * pixels_per_m)),
                               static_cast<float>(-box.pose[2] * 180.0 / std::numbers::pi));
    cv::Point2f corners[4];
    rect.points(corners);
    std::vector<cv::Point> polygon(corners, corners + 4);
    cv::fillConvexPoly(c.image(), polygon,
                       cv::Scalar(box.color_bgr[0], box.color_bgr[1], box.color_bgr[2]));
  }
  for (const auto& robot : scenario.robots)
    if (robot.has_target)
      cv::circle(c.image(), c.px({robot.target.x_m, robot.target.y_m}),
                 c.len(robot.target.radius_m), cv::Scalar(0, 220, 255), 2);
  for (std::size_t i = 0; i < sim.records().size(); ++i) {
    const RobotRecord& r = sim.records()[i];
    const cv::Scalar colour = r.team == "red" ? cv::Scalar(40, 40, 230) : cv::Scalar(230, 90, 30);
    // One polyline per walked stretch: a placement by hand (teleport) is not drawn as a path.
    std::vector<std::vector<cv::Point>> stretches(1);
    for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
      if (k > 0 &&
          (r.trajectory[k].pose.translation_m - r.trajectory[k - 1].pose.translation_m).norm() >
              0.3)
        stretches.emplace_back();
      stretches.back().push_back(c.px(r.trajectory[k].pose.translation_m));
    }
    cv::polylines(c.image(), stretches, false, colour, 2, cv::LINE_AA);
    cv::circle(c.image(), stretches.front().front(), 4, colour, cv::FILLED);
    const Pose2D end = r.trajectory.back().pose;
    cv::circle(c.image(), c.px(end.translation_m), c.len(PhysicsWorld::kRobotRadius_m), colour, 2,
               cv::LINE_AA);
    const Eigen::Vector2d nose =
        end.translation_m +
        PhysicsWorld::kRobotRadius_m *
            Eigen::Vector2d(std::cos(end.rotation_rad), std::sin(end.rotation_rad));
    cv::line(c.image(), c.px(end.translation_m), c.px(nose), colour, 2);
    cv::putText(c.image(), std::to_string(r.id), c.px(end.translation_m) + cv::Point(8, -8),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, kWhite, 1, cv::LINE_AA);
    for (const auto& contact : r.contacts) {
      if (contact.partner.kind == EntityKind::ball) continue;
      cv::drawMarker(c.image(), c.px(contact.position_m), cv::Scalar(0, 255, 255),
                     cv::MARKER_TILTED_CROSS, 14, 2);
    }
  }
  if (world.ball()) {
    const b2Vec2 b = world.ball()->GetPosition();
    cv::circle(c.image(), c.px({b.x, b.y}), c.len(scenario.ball.radius_m), cv::Scalar(0, 140, 255),
               cv::FILLED);
  }
  return c.image();
}

}  // namespace cuefusion::sim2d
