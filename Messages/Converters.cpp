#include "Messages/Converters.h"

#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Infrastructure/OdometryData.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Motion/HeadRequest.h"
#include "Representations/Motion/WalkRequest.h"

namespace cuefusion {

cuefusion_msgs::FrameInputs makeFrameInputs(int robot_id, Blackboard& blackboard) {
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
    m.image_bgr.assign(continuous.data, continuous.data + continuous.total() * 3);
  }
  m.image_size = static_cast<int32_t>(m.image_bgr.size());
  m.head_yaw_rad = joints.head_yaw_rad;
  m.head_pitch_rad = joints.head_pitch_rad;
  m.sonar_left_m = sonar.left_distance_m;
  m.sonar_right_m = sonar.right_distance_m;
  m.sonar_updated = sonar.updated;
  m.odometry_x_m = odometry.pose.translation_m.x();
  m.odometry_y_m = odometry.pose.translation_m.y();
  m.odometry_theta_rad = odometry.pose.rotation_rad;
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
  bool ok = true;
  const auto expected = static_cast<std::size_t>(m.image_width) *
                        static_cast<std::size_t>(m.image_height) * 3U;
  if (m.image_size > 0 && m.image_width > 0 && m.image_height > 0 &&
      m.image_bgr.size() == expected) {
    image.bgr = cv::Mat(m.image_height, m.image_width, CV_8UC3);
    std::copy(m.image_bgr.begin(), m.image_bgr.end(), image.bgr.data);
  } else {
    ok = m.image_size == 0;
    image.bgr = cv::Mat();
  }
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

}  // namespace cuefusion
