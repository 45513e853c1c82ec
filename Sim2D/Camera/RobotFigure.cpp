#include "Sim2D/Camera/RobotFigure.h"

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion::sim2d {

namespace {

// Dimensions of a 0.58 m NAO (metres), scaled to the robot's height.
constexpr double kNominalHeight_m = 0.58;
const cv::Vec3f kWhite(232, 234, 236);
const cv::Vec3f kLightGrey(190, 192, 195);
const cv::Vec3f kGrey(128, 128, 134);
const cv::Vec3f kDark(52, 50, 55);
const cv::Vec3f kEye(215, 205, 150);

/// Builds parts in the robot's own frame and maps them to the field.
class FigureBuilder {
 public:
  FigureBuilder(const RenderRobot& robot, std::vector<Solid>& out)
      : pose_(robot.pose), scale_(robot.height_m / kNominalHeight_m), out_(out) {}

  Solid& box(double x, double y, double z, double hx, double hy, double hz, const cv::Vec3f& color,
             ColorClass cls) {
    const Eigen::Vector2d c = transformPoint(pose_, Eigen::Vector2d(x, y) * scale_);
    out_.push_back(makeBox({c.x(), c.y(), z * scale_}, Eigen::Vector3d(hx, hy, hz) * scale_,
                           pose_.rotation_rad, color, cls));
    return out_.back();
  }

  Solid& prism(double x, double y, double rx, double ry, double z0, double z1, int sides,
               const cv::Vec3f& color, ColorClass cls) {
    const Eigen::Vector2d c = transformPoint(pose_, Eigen::Vector2d(x, y) * scale_);
    out_.push_back(makePrism(c, Eigen::Vector2d(rx, ry) * scale_, z0 * scale_, z1 * scale_,
                             pose_.rotation_rad, sides, color, cls));
    return out_.back();
  }

  [[nodiscard]] double scale() const { return scale_; }

 private:
  Pose2D pose_;
  double scale_;
  std::vector<Solid>& out_;
};

}  // namespace

cv::Vec3f teamColor(TeamColor team) {
  return team == TeamColor::red ? cv::Vec3f(38, 36, 196) : cv::Vec3f(190, 86, 24);
}

ColorClass teamColorClass(TeamColor team) {
  return team == TeamColor::red ? ColorClass::robot_red : ColorClass::robot_blue;
}

double robotFootprintRadius(const RenderRobot& robot) {
  return 0.15 * robot.height_m / kNominalHeight_m;
}

void appendRobotFigure(const RenderRobot& robot, std::vector<Solid>& solids) {
  constexpr ColorClass body = ColorClass::robot_white;
  const cv::Vec3f team = teamColor(robot.team);
  const ColorClass team_class = teamColorClass(robot.team);
  FigureBuilder b(robot, solids);
  const double s = b.scale();

  for (const double side : {-1.0, 1.0}) {
    const double y = 0.05 * side;
    b.box(0.02, y, 0.015, 0.08, 0.045, 0.015, kLightGrey, body);  // foot
    b.prism(0.0, y, 0.040, 0.037, 0.03, 0.145, 6, kWhite, body);  // shin
    Solid& thigh = b.prism(0.0, y, 0.045, 0.042, 0.145, 0.27, 6, kWhite, body);
    addBandDecal(thigh.faces[0], 0.145 * s, 0.175 * s, 0.1, 0.9, kGrey, body);  // knee
  }
  b.box(0.0, 0.0, 0.285, 0.045, 0.085, 0.02, kGrey, body);  // pelvis

  Solid& torso = b.box(0.0, 0.0, 0.38, 0.05, 0.075, 0.075, kWhite, body);
  addBandDecal(torso.faces[0], 0.345 * s, 0.43 * s, 0.2, 0.8, team, team_class);  // chest patch
  addBandDecal(torso.faces[0], 0.312 * s, 0.322 * s, 0.1, 0.9, kGrey, body);      // belt line
  b.box(-0.062, 0.0, 0.39, 0.013, 0.055, 0.05, kGrey, body);                      // backpack

  for (const double side : {-1.0, 1.0}) {
    const double y = 0.105 * side;
    b.box(0.0, 0.1 * side, 0.43, 0.035, 0.03, 0.03, team, team_class);  // shoulder
    b.prism(0.005, y, 0.028, 0.026, 0.33, 0.40, 6, team, team_class);   // upper arm
    b.prism(0.01, y, 0.025, 0.025, 0.235, 0.33, 6, kWhite, body);       // forearm
    b.prism(0.015, y, 0.02, 0.018, 0.2, 0.235, 6, kGrey, body);         // hand
  }
  b.prism(0.0, 0.0, 0.025, 0.025, 0.455, 0.485, 6, kDark, body);  // neck

  Solid& head = b.prism(0.0, 0.0, 0.058, 0.064, 0.485, 0.58, 8, kWhite, body);
  for (int i = 0; i < 8; ++i) {
    addBandDecal(head.faces[static_cast<std::size_t>(i)], 0.553 * s, 0.58 * s, 0.0, 1.0, team,
                 team_class);
  }
  head.faces[8].color_bgr = team;  // crown
  head.faces[8].color_class = team_class;
  for (const int i : {7, 0, 1}) {  // visor across the front faces
    addBandDecal(head.faces[static_cast<std::size_t>(i)], 0.508 * s, 0.54 * s, 0.0, 1.0, kDark,
                 body);
  }
  addBandDecal(head.faces[0], 0.517 * s, 0.532 * s, 0.12, 0.36, kEye, body);
  addBandDecal(head.faces[0], 0.517 * s, 0.532 * s, 0.64, 0.88, kEye, body);
  for (const int i : {2, 6}) {  // ears
    addBandDecal(head.faces[static_cast<std::size_t>(i)], 0.5 * s, 0.54 * s, 0.2, 0.8, kGrey, body);
  }
  addBandDecal(head.faces[4], 0.497 * s, 0.545 * s, 0.15, 0.85, kLightGrey, body);  // back panel
}

}  // namespace cuefusion::sim2d
