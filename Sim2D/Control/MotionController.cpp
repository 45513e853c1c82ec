#include "Sim2D/Control/MotionController.h"

#include <algorithm>
#include <cmath>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion::sim2d {

namespace {

HeadRequest headOf(const RobotSettings& robot) {
  HeadRequest head;
  head.yaw_rad = robot.head_yaw_rad;
  head.pitch_rad = robot.head_pitch_rad;
  return head;
}

class StandController : public MotionController {
 public:
  explicit StandController(HeadRequest head) : head_(head) {}
  ControllerOutput update(const ControllerInput& /*input*/) override { return {{}, head_, {}}; }

 private:
  HeadRequest head_;
};

/// Segments of constant speed and turn rate with random lengths; turns back from the walls.
class RandomWalkController : public MotionController {
 public:
  RandomWalkController(const RobotSettings& robot, const WalkLimits& limits, std::mt19937_64 rng)
      : settings_(robot.controller), limits_(limits), head_(headOf(robot)), rng_(rng) {}

  ControllerOutput update(const ControllerInput& in) override {
    if (in.time_s >= segment_end_s_) newSegment(in.time_s);
    ControllerOutput out{{speed_mps_, 0.0, turn_radps_}, head_, {}};
    const Eigen::Vector2d p = in.pose.translation_m;
    const Eigen::Vector2d inner = in.carpet_half_m.array() - settings_.border_margin_m;
    const bool outside = std::abs(p.x()) > inner.x() || std::abs(p.y()) > inner.y();
    if (outside) {
      // Head back towards the centre until facing inwards, then continue the segment.
      const double to_centre = normalizeAngle(std::atan2(-p.y(), -p.x()) - in.pose.rotation_rad);
      if (std::abs(to_centre) > 0.5) {
        out.walk.vx_mps = 0.3 * speed_mps_;
        out.walk.omega_radps = std::copysign(limits_.max_turn_radps, to_centre);
      }
    }
    return out;
  }

 private:
  void newSegment(double now_s) {
    auto uniform = [this](const std::vector<double>& range) {
      return std::uniform_real_distribution<double>(range[0], range[1])(rng_);
    };
    speed_mps_ = uniform(settings_.speed_range_mps);
    turn_radps_ = uniform(settings_.turn_rate_range_radps);
    segment_end_s_ = now_s + uniform(settings_.segment_duration_range_s);
  }
  ControllerSettings settings_;
  WalkLimits limits_;
  HeadRequest head_;
  std::mt19937_64 rng_;
  double segment_end_s_ = -1.0;
  double speed_mps_ = 0.0;
  double turn_radps_ = 0.0;
};

/// Walks through the waypoints in order (looping if asked), facing where it walks.
class WaypointController : public MotionController {
 public:
  WaypointController(const RobotSettings& robot, const WalkLimits& limits)
      : settings_(robot.controller), limits_(limits), head_(headOf(robot)) {}

  ControllerOutput update(const ControllerInput& in) override {
    const auto& points = settings_.waypoints;
    ControllerOutput out{{}, head_, {}};
    if (next_ >= points.size()) return out;
    const Eigen::Vector2d target(points[next_][0], points[next_][1]);
    if ((target - in.pose.translation_m).norm() < settings_.arrival_tolerance_m) {
      ++next_;
      if (next_ >= points.size() && settings_.loop) next_ = 0;
      return out;
    }
    out.walk = walkTowards(in.pose, target, settings_.speed_mps, settings_.arrival_tolerance_m,
                           true, limits_);
    return out;
  }

 private:
  ControllerSettings settings_;
  WalkLimits limits_;
  HeadRequest head_;
  std::size_t next_ = 0;
};

/// At each step's time, walks to (or is placed at) the step's pose.
class ScriptedController : public MotionController {
 public:
  ScriptedController(const RobotSettings& robot, const WalkLimits& limits)
      : settings_(robot.controller), limits_(limits), head_(headOf(robot)) {}

  ControllerOutput update(const ControllerInput& in) override {
    ControllerOutput out{{}, head_, {}};
    const auto& script = settings_.script;
    while (started_ < script.size() && script[started_].time_s <= in.time_s) {
      if (script[started_].teleport)
        out.teleport =
            Pose2D{{script[started_].x_m, script[started_].y_m}, script[started_].rotation_rad};
      ++started_;
    }
    if (started_ == 0 || out.teleport) return out;
    const ScriptStep& step = script[started_ - 1];
    const Eigen::Vector2d target(step.x_m, step.y_m);
    if ((target - in.pose.translation_m).norm() > settings_.arrival_tolerance_m) {
      out.walk = walkTowards(in.pose, target, settings_.speed_mps, settings_.arrival_tolerance_m,
                             true, limits_);
    } else {
      const double error = normalizeAngle(step.rotation_rad - in.pose.rotation_rad);
      out.walk.omega_radps =
          std::clamp(2.0 * error, -limits_.max_turn_radps, limits_.max_turn_radps);
    }
    return out;
  }

 private:
  ControllerSettings settings_;
  WalkLimits limits_;
  HeadRequest head_;
  std::size_t started_ = 0;
};

/// Walks straight at the target zone's centre and stops inside it (ignores obstacles).
class GoToTargetController : public MotionController {
 public:
  GoToTargetController(const RobotSettings& robot, const WalkLimits& limits)
      : settings_(robot.controller),
        limits_(limits),
        head_(headOf(robot)),
        target_(robot.target.x_m, robot.target.y_m),
        tolerance_m_(std::min(robot.controller.arrival_tolerance_m, robot.target.radius_m)) {}

  ControllerOutput update(const ControllerInput& in) override {
    return {walkTowards(in.pose, target_, settings_.speed_mps, tolerance_m_, false, limits_),
            head_,
            {}};
  }

 private:
  ControllerSettings settings_;
  WalkLimits limits_;
  HeadRequest head_;
  Eigen::Vector2d target_;
  double tolerance_m_;
};

}  // namespace

WalkRequest walkTowards(const Pose2D& pose, const Eigen::Vector2d& target_m, double speed_mps,
                        double tolerance_m, bool omnidirectional, const WalkLimits& limits) {
  const Eigen::Vector2d rel = inverseTransformPoint(pose, target_m);
  const double distance = rel.norm();
  if (distance < tolerance_m) return {};
  const double bearing = std::atan2(rel.y(), rel.x());
  // Slow down over the last 0.5 m so the robot stops inside the zone instead of overshooting.
  const double speed = std::min(speed_mps, std::max(0.05, distance));
  WalkRequest walk;
  walk.omega_radps = std::clamp(2.0 * bearing, -limits.max_turn_radps, limits.max_turn_radps);
  if (omnidirectional) {
    walk.vx_mps = speed * rel.x() / distance;
    walk.vy_mps = speed * rel.y() / distance;
  } else {
    const double facing = std::max(0.0, std::cos(bearing));
    walk.vx_mps = speed * facing * facing;
  }
  return walk;
}

std::unique_ptr<MotionController> makeController(const RobotSettings& robot,
                                                 const WalkLimits& limits, std::mt19937_64 rng) {
  const std::string& type = robot.controller.type;
  if (type == "random_walk") return std::make_unique<RandomWalkController>(robot, limits, rng);
  if (type == "waypoints") return std::make_unique<WaypointController>(robot, limits);
  if (type == "scripted") return std::make_unique<ScriptedController>(robot, limits);
  if (type == "go_to_target") return std::make_unique<GoToTargetController>(robot, limits);
  if (type == "cognition") return nullptr;
  return std::make_unique<StandController>(headOf(robot));
}

}  // namespace cuefusion::sim2d
