#include "Messages/Converters.h"

#include <opencv2/imgcodecs.hpp>

#include "Representations/Behavior/ActivationGraph.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Infrastructure/OdometryData.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Motion/HeadRequest.h"
#include "Representations/Motion/WalkRequest.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion {

namespace {
constexpr const char* kPngFormat = "png";

/// The message's image, or an empty one when it does not decode to its stated size.
cv::Mat decodedImage(const cuefusion_msgs::FrameInputs& m) {
  if (m.image_size <= 0 || m.image_width <= 0 || m.image_height <= 0) return {};
  cv::Mat bgr;
  if (m.image_format.empty()) {
    const auto expected =
        static_cast<std::size_t>(m.image_width) * static_cast<std::size_t>(m.image_height) * 3U;
    if (m.image_data.size() != expected) return {};
    bgr = cv::Mat(m.image_height, m.image_width, CV_8UC3);
    std::copy(m.image_data.begin(), m.image_data.end(), bgr.data);
  } else if (m.image_format == kPngFormat) {
    bgr = cv::imdecode(m.image_data, cv::IMREAD_COLOR);
  }
  if (bgr.empty() || bgr.type() != CV_8UC3 || bgr.cols != m.image_width ||
      bgr.rows != m.image_height)
    return {};
  return bgr;
}
}  // namespace

cuefusion_msgs::FrameInputs makeFrameInputs(int robot_id, Blackboard& blackboard,
                                            ImageFormat format) {
  cuefusion_msgs::FrameInputs m{};
  const auto& frame = blackboard.get<FrameInfo>();
  const auto& image = blackboard.get<CameraImage>();
  const auto& info = blackboard.get<CameraInfo>();
  const auto& joints = blackboard.get<JointAngles>();
  const auto& sonar = blackboard.get<SonarData>();
  const auto& odometry = blackboard.get<OdometryData>();
  m.robot_id = robot_id;
  m.cycle = frame.cycle;
  m.time_s = frame.time_s;
  m.image_width = info.width_px;
  m.image_height = info.height_px;
  m.fx_px = info.fx_px;
  m.fy_px = info.fy_px;
  m.cx_px = info.cx_px;
  m.cy_px = info.cy_px;
  m.image_time_s = image.time_s;
  if (!image.bgr.empty() && image.bgr.type() == CV_8UC3) {
    const cv::Mat continuous = image.bgr.isContinuous() ? image.bgr : image.bgr.clone();
    m.image_width = continuous.cols;
    m.image_height = continuous.rows;
    if (format == ImageFormat::png) {
      // Huffman coding only, at level 1: the renderer's sensor noise leaves little for matching
      // or row filters to find, so this is smaller and faster than the default
      // (docs/architecture.md).
      cv::imencode(".png", continuous, m.image_data,
                   {cv::IMWRITE_PNG_COMPRESSION, 1, cv::IMWRITE_PNG_STRATEGY,
                    cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY});
      m.image_format = kPngFormat;
    } else {
      m.image_data.assign(continuous.data, continuous.data + continuous.total() * 3);
    }
  }
  m.image_size = static_cast<int32_t>(m.image_data.size());
  m.head_yaw_rad = joints.head_yaw_rad;
  m.head_pitch_rad = joints.head_pitch_rad;
  m.sonar_left_m = sonar.left_distance_m;
  m.sonar_right_m = sonar.right_distance_m;
  m.sonar_updated = sonar.updated;
  m.odometry_x_m = odometry.pose.translation_m.x();
  m.odometry_y_m = odometry.pose.translation_m.y();
  m.odometry_theta_rad = odometry.pose.rotation_rad;
  const auto& game = blackboard.get<GameState>();
  m.game_state = static_cast<int8_t>(game.state);
  m.penalized = game.penalized;
  m.team_number = game.team_number;
  m.player_number = game.player_number;
  return m;
}

bool applyFrameInputs(const cuefusion_msgs::FrameInputs& m, Blackboard& blackboard) {
  auto& frame = blackboard.get<FrameInfo>();
  frame.cycle = m.cycle;
  frame.time_s = m.time_s;
  auto& info = blackboard.get<CameraInfo>();
  info.width_px = m.image_width;
  info.height_px = m.image_height;
  info.fx_px = m.fx_px;
  info.fy_px = m.fy_px;
  info.cx_px = m.cx_px;
  info.cy_px = m.cy_px;
  auto& image = blackboard.get<CameraImage>();
  image.time_s = m.image_time_s;
  image.bgr = decodedImage(m);
  bool ok = !image.bgr.empty() || m.image_size == 0;
  auto& joints = blackboard.get<JointAngles>();
  joints.head_yaw_rad = m.head_yaw_rad;
  joints.head_pitch_rad = m.head_pitch_rad;
  auto& sonar = blackboard.get<SonarData>();
  sonar.left_distance_m = m.sonar_left_m;
  sonar.right_distance_m = m.sonar_right_m;
  sonar.updated = m.sonar_updated;
  auto& odometry = blackboard.get<OdometryData>();
  odometry.pose.translation_m = {m.odometry_x_m, m.odometry_y_m};
  odometry.pose.rotation_rad = m.odometry_theta_rad;
  auto& game = blackboard.get<GameState>();
  constexpr auto kLastState = static_cast<int8_t>(GameState::State::finished);
  const bool known_state = m.game_state >= 0 && m.game_state <= kLastState;
  game.state =
      known_state ? static_cast<GameState::State>(m.game_state) : GameState::State::initial;
  ok = ok && known_state;
  game.penalized = m.penalized;
  game.team_number = m.team_number;
  game.player_number = m.player_number;
  return ok;
}

cuefusion_msgs::WalkCommand makeWalkCommand(int robot_id, Blackboard& blackboard) {
  const auto& walk = blackboard.get<WalkRequest>();
  const auto& head = blackboard.get<HeadRequest>();
  cuefusion_msgs::WalkCommand m{};
  m.robot_id = robot_id;
  m.cycle = blackboard.get<FrameInfo>().cycle;
  m.vx_mps = walk.vx_mps;
  m.vy_mps = walk.vy_mps;
  m.omega_radps = walk.omega_radps;
  m.head_yaw_rad = head.yaw_rad;
  m.head_pitch_rad = head.pitch_rad;
  return m;
}

void applyWalkCommand(const cuefusion_msgs::WalkCommand& m, Blackboard& blackboard) {
  auto& walk = blackboard.get<WalkRequest>();
  walk.vx_mps = m.vx_mps;
  walk.vy_mps = m.vy_mps;
  walk.omega_radps = m.omega_radps;
  auto& head = blackboard.get<HeadRequest>();
  head.yaw_rad = m.head_yaw_rad;
  head.pitch_rad = m.head_pitch_rad;
}

cuefusion_msgs::BehaviorActivation makeBehaviorActivation(int robot_id, Blackboard& blackboard) {
  cuefusion_msgs::BehaviorActivation m{};
  m.robot_id = robot_id;
  m.cycle = blackboard.get<FrameInfo>().cycle;
  for (const ActiveOption& o : blackboard.get<ActivationGraph>().options)
    m.options.push_back({o.option, o.state, o.depth, o.option_time_s, o.state_time_s});
  m.option_count = static_cast<int32_t>(m.options.size());
  return m;
}

cuefusion_msgs::SimTruth makeSimTruth(int robot_id, Blackboard& blackboard) {
  const auto& truth = blackboard.get<GroundTruth>();
  cuefusion_msgs::SimTruth m{};
  m.robot_id = robot_id;
  m.cycle = blackboard.get<FrameInfo>().cycle;
  m.valid = truth.valid;
  m.robot_x_m = truth.robot_pose.translation_m.x();
  m.robot_y_m = truth.robot_pose.translation_m.y();
  m.robot_theta_rad = truth.robot_pose.rotation_rad;
  for (const auto& o : truth.obstacles) {
    cuefusion_msgs::SimTruthObstacle e{};
    e.id = o.id;
    e.is_robot = o.is_robot;
    e.x_m = o.position_m.x();
    e.y_m = o.position_m.y();
    e.vx_mps = o.velocity_mps.x();
    e.vy_mps = o.velocity_mps.y();
    e.radius_m = o.radius_m;
    e.distance_m = o.distance_m;
    e.bearing_rad = o.bearing_rad;
    e.in_view = o.in_view;
    e.box_x_px = o.box_x_px;
    e.box_y_px = o.box_y_px;
    e.box_width_px = o.box_width_px;
    e.box_height_px = o.box_height_px;
    e.visible_fraction = o.visible_fraction;
    m.obstacles.push_back(e);
  }
  m.obstacle_count = static_cast<int32_t>(m.obstacles.size());
  return m;
}

void applySimTruth(const cuefusion_msgs::SimTruth& m, Blackboard& blackboard) {
  auto& truth = blackboard.get<GroundTruth>();
  truth.valid = m.valid;
  truth.robot_pose = {{m.robot_x_m, m.robot_y_m}, m.robot_theta_rad};
  truth.obstacles.clear();
  for (const auto& e : m.obstacles) {
    GroundTruthObstacle o;
    o.id = e.id;
    o.is_robot = e.is_robot;
    o.position_m = {e.x_m, e.y_m};
    o.velocity_mps = {e.vx_mps, e.vy_mps};
    o.radius_m = e.radius_m;
    o.distance_m = e.distance_m;
    o.bearing_rad = e.bearing_rad;
    o.in_view = e.in_view;
    o.box_x_px = e.box_x_px;
    o.box_y_px = e.box_y_px;
    o.box_width_px = e.box_width_px;
    o.box_height_px = e.box_height_px;
    o.visible_fraction = e.visible_fraction;
    truth.obstacles.push_back(o);
  }
}

bool applyCycleTruth(const std::optional<cuefusion_msgs::SimTruth>& truth, std::int64_t cycle,
                     Blackboard& blackboard) {
  if (truth && truth->cycle == cycle) {
    applySimTruth(*truth, blackboard);
    return true;
  }
  blackboard.get<GroundTruth>() = GroundTruth{};
  return false;
}

}  // namespace cuefusion
