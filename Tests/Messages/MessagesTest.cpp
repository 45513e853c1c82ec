// LCM messages: blackboard <-> message round trips, cycle logs, memq publish/subscribe.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include "Messages/Converters.h"
#include "Framework/ModuleRegistry.h"
#include "Messages/CycleLog.h"
#include "Messages/LcmRobotLink.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Infrastructure/OdometryData.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Motion/HeadRequest.h"
#include "Representations/Motion/WalkRequest.h"

namespace cuefusion {
namespace {

void fill(Blackboard& b, int cycle) {
  b.get<FrameInfo>() = {cycle, cycle / 30.0, 1.0 / 30.0};
  auto& info = b.get<CameraInfo>();
  info.width_px = 8;
  info.height_px = 6;
  info.fx_px = 7.5;
  info.cx_px = 3.5;
  cv::Mat image(6, 8, CV_8UC3);
  cv::RNG rng(static_cast<std::uint64_t>(cycle) + 1);  // fixed content per cycle
  rng.fill(image, cv::RNG::UNIFORM, 0, 255);
  b.get<CameraImage>() = {image, cycle / 30.0};
  b.get<JointAngles>() = {0.25, -0.125};
  b.get<SonarData>() = {0.75, std::numeric_limits<double>::quiet_NaN(), true};
  b.get<OdometryData>().pose = {Eigen::Vector2d(1.5, -2.0), 0.3};
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("cuefusion-" + std::to_string(getpid()) + "-" + name))
      .string();
}

TEST(Messages, FrameInputsRoundTripThroughTheWireFormat) {
  Blackboard source;
  fill(source, 12);
  const auto message = makeFrameInputs(3, source);
  std::vector<char> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  ASSERT_EQ(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  cuefusion_msgs::FrameInputs decoded;
  ASSERT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  Blackboard target;
  ASSERT_TRUE(applyFrameInputs(decoded, target));
  EXPECT_EQ(target.get<FrameInfo>().cycle, 12);
  EXPECT_EQ(target.get<FrameInfo>().time_s, source.get<FrameInfo>().time_s);
  EXPECT_EQ(cv::norm(target.get<CameraImage>().bgr, source.get<CameraImage>().bgr, cv::NORM_INF),
            0.0);
  EXPECT_EQ(target.get<CameraInfo>().fx_px, 7.5);
  EXPECT_EQ(target.get<JointAngles>().head_pitch_rad, -0.125);
  EXPECT_EQ(target.get<SonarData>().left_distance_m, 0.75);
  EXPECT_TRUE(std::isnan(target.get<SonarData>().right_distance_m));
  EXPECT_TRUE(target.get<SonarData>().updated);
  EXPECT_EQ(target.get<OdometryData>().pose.translation_m, Eigen::Vector2d(1.5, -2.0));
}

TEST(Messages, InconsistentImageSizeGivesAnEmptyImage) {
  Blackboard source;
  fill(source, 1);
  auto message = makeFrameInputs(0, source);
  message.image_width = 9;  // no longer matches the pixel data
  Blackboard target;
  EXPECT_FALSE(applyFrameInputs(message, target));
  EXPECT_TRUE(target.get<CameraImage>().bgr.empty());
  EXPECT_EQ(target.get<SonarData>().left_distance_m, 0.75);  // the rest still arrives
}

TEST(Messages, CycleLogRoundTripAndIsByteIdentical) {
  const auto first = tempPath("a.lcmlog");
  const auto second = tempPath("b.lcmlog");
  for (const auto& path : {first, second}) {
    CycleLogWriter writer(path);
    for (int cycle = 0; cycle < 5; ++cycle) {
      Blackboard b;
      fill(b, cycle);
      b.get<WalkRequest>() = {0.1 * cycle, 0.0, -0.2};
      writer.writeInputs(0, b);
      writer.writeOutputs(0, b);
    }
  }
  std::ifstream a(first, std::ios::binary);
  std::ifstream b(second, std::ios::binary);
  const std::string bytes_a((std::istreambuf_iterator<char>(a)), {});
  const std::string bytes_b((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(bytes_a, bytes_b);

  CycleLogReader reader(first);
  int inputs = 0;
  int walks = 0;
  while (auto event = reader.next()) {
    if (const auto* in = std::get_if<cuefusion_msgs::FrameInputs>(&*event)) {
      EXPECT_EQ(in->cycle, inputs);
      ++inputs;
    } else if (const auto* walk = std::get_if<cuefusion_msgs::WalkCommand>(&*event)) {
      EXPECT_DOUBLE_EQ(walk->vx_mps, 0.1 * walks);
      ++walks;
    }
  }
  EXPECT_EQ(inputs, 5);
  EXPECT_EQ(walks, 5);
  EXPECT_EQ(reader.undecodable(), 0);
  std::filesystem::remove(first);
  std::filesystem::remove(second);
}

TEST(Messages, CorruptEventsAreCountedAndSkipped) {
  const auto path = tempPath("corrupt.lcmlog");
  {
    lcm::LogFile file(path, "w");
    std::vector<char> garbage(7, 'x');
    lcm::LogEvent event{};
    event.channel = inputsChannel(0);
    event.datalen = static_cast<int32_t>(garbage.size());
    event.data = garbage.data();
    file.writeEvent(&event);
  }
  CycleLogReader reader(path);
  EXPECT_FALSE(reader.next().has_value());
  EXPECT_EQ(reader.undecodable(), 1);
  std::filesystem::remove(path);
}

TEST(Messages, MissingLogIsAClearError) {
  EXPECT_THROW(CycleLogReader("/nonexistent/dir/log.lcmlog"), Error);
}

/// Collects WalkCommand messages delivered by LCM (through the C API, as LcmRobotLink does).
struct WalkReceiver {
  std::vector<cuefusion_msgs::WalkCommand> received;
  static void onWalk(const lcm_recv_buf_t* buffer, const char* /*channel*/, void* self) {
    cuefusion_msgs::WalkCommand message;
    if (message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) >= 0) {
      static_cast<WalkReceiver*>(self)->received.push_back(message);
    }
  }
};

TEST(Messages, WalkCommandOverMemq) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  WalkReceiver receiver;
  lcm_subscribe(lcm.getUnderlyingLCM(), walkChannel(2).c_str(), &WalkReceiver::onWalk, &receiver);
  Blackboard b;
  b.get<WalkRequest>() = {0.2, -0.05, 0.4};
  b.get<HeadRequest>().yaw_rad = 0.5;
  const auto sent = makeWalkCommand(2, b);
  lcm.publish(walkChannel(2), &sent);
  ASSERT_EQ(lcm.handleTimeout(1000), 1);
  ASSERT_EQ(receiver.received.size(), 1U);
  Blackboard target;
  applyWalkCommand(receiver.received.front(), target);
  EXPECT_EQ(target.get<WalkRequest>().vy_mps, -0.05);
  EXPECT_EQ(target.get<HeadRequest>().yaw_rad, 0.5);
}

}  // namespace
}  // namespace cuefusion

namespace cuefusion {

/// Walks forward at the left sonar distance per second (a checkable function of the inputs).
class LinkToyWalker : public Module<> {
 public:
  Requires<SonarData> sonar{this};
  Provides<WalkRequest> walk{this};
  void update(WalkRequest& out) { out.vx_mps = sonar->left_distance_m; }
};
CUEFUSION_MODULE(LinkToyWalker, "Test")

namespace {

TEST(Messages, RemoteCognitionAnswersEachCycleOverLcm) {
  const auto root = std::filesystem::temp_directory_path() /
                    ("cuefusion-link-" + std::to_string(getpid()));
  std::filesystem::create_directories(root / "Default");
  std::ofstream(root / "Default" / "modules.yaml")
      << "boundary: [SonarData]\nproviders:\n  WalkRequest: LinkToyWalker\n";
  Cognition cognition(ConfigPaths{root, "", ""}, 4);
  lcm::LCM lcm("memq://");
  LcmRobotServer server(lcm, cognition, 4);
  LcmRobotClient client(lcm, 4);
  for (int cycle = 0; cycle < 3; ++cycle) {
    Blackboard sensors;
    fill(sensors, cycle);
    sensors.get<SonarData>().left_distance_m = 0.5 + cycle;
    const auto answer = client.exchange(makeFrameInputs(4, sensors), 1000);
    ASSERT_TRUE(answer.has_value());
    EXPECT_EQ(answer->cycle, cycle);
    EXPECT_DOUBLE_EQ(answer->vx_mps, 0.5 + cycle);
  }
  EXPECT_EQ(server.cycles(), 3);
  EXPECT_EQ(client.timeouts(), 0);
  std::filesystem::remove_all(root);
}

TEST(Messages, ClientTimesOutWithoutARobotAndCountsIt) {
  lcm::LCM lcm("memq://");
  LcmRobotClient client(lcm, 9);
  Blackboard sensors;
  fill(sensors, 0);
  EXPECT_FALSE(client.exchange(makeFrameInputs(9, sensors), 20).has_value());
  EXPECT_EQ(client.timeouts(), 1);
}

}  // namespace
}  // namespace cuefusion
