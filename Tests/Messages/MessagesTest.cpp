// LCM messages: blackboard <-> message round trips, cycle logs, memq publish/subscribe.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>

#include "Framework/ModuleRegistry.h"
#include "Messages/Converters.h"
#include "Messages/CycleLog.h"
#include "Messages/LcmRobotLink.h"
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
#include "Tests/Support/TempConfig.h"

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
  b.get<GameState>() = {GameState::State::set, true, 7, 3};
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("cuefusion-" + std::to_string(getpid()) + "-" + name))
      .string();
}

/// The message encoded and decoded again, as it crosses a process boundary or a log.
template <class Message>
Message throughTheWire(const Message& message) {
  std::vector<char> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  EXPECT_EQ(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  Message decoded;
  EXPECT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return decoded;
}

TEST(Messages, FrameInputsRoundTripThroughTheWireFormat) {
  Blackboard source;
  fill(source, 12);
  const cuefusion_msgs::FrameInputs decoded = throughTheWire(makeFrameInputs(3, source));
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
  const GameState& game = target.get<GameState>();
  EXPECT_EQ(game.state, GameState::State::set);
  EXPECT_TRUE(game.penalized);
  EXPECT_EQ(game.team_number, 7);
  EXPECT_EQ(game.player_number, 3);
}

TEST(Messages, AnUnknownGameStateStandsTheRobotAndIsReported) {
  Blackboard source;
  fill(source, 2);
  auto message = makeFrameInputs(0, source);
  message.game_state = 9;
  Blackboard target;
  EXPECT_FALSE(applyFrameInputs(message, target));
  EXPECT_EQ(target.get<GameState>().state, GameState::State::initial);
  EXPECT_EQ(target.get<GameState>().team_number, 7);  // the rest still arrives
  EXPECT_FALSE(target.get<CameraImage>().bgr.empty());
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

TEST(Messages, FrameInputsAsPngCarryTheSamePixels) {
  Blackboard source;
  fill(source, 3);
  const auto message = makeFrameInputs(0, source, ImageFormat::png);
  EXPECT_EQ(message.image_format, "png");
  Blackboard target;
  ASSERT_TRUE(applyFrameInputs(message, target));
  EXPECT_EQ(cv::norm(target.get<CameraImage>().bgr, source.get<CameraImage>().bgr, cv::NORM_INF),
            0.0);
}

TEST(Messages, AnUndecodableOrUnknownImageGivesAnEmptyImageAndTheRestArrives) {
  Blackboard source;
  fill(source, 4);
  auto cut = makeFrameInputs(0, source, ImageFormat::png);
  cut.image_data.resize(cut.image_data.size() / 2);
  cut.image_size = static_cast<int32_t>(cut.image_data.size());
  auto unknown = makeFrameInputs(0, source);
  unknown.image_format = "jpeg2000";
  auto wrong_size = makeFrameInputs(0, source, ImageFormat::png);
  wrong_size.image_width = 16;  // the PNG decodes to 8 pixels wide
  for (const auto* message : {&cut, &unknown, &wrong_size}) {
    Blackboard target;
    EXPECT_FALSE(applyFrameInputs(*message, target)) << message->image_format;
    EXPECT_TRUE(target.get<CameraImage>().bgr.empty());
    EXPECT_EQ(target.get<SonarData>().left_distance_m, 0.75);
  }
}

TEST(Messages, SimTruthRoundTripsThroughTheWireFormat) {
  Blackboard source;
  fill(source, 9);
  GroundTruth& truth = source.get<GroundTruth>();
  truth.valid = true;
  truth.robot_pose = {{-1.25, 0.5}, 0.75};
  GroundTruthObstacle o;
  o.id = 3;
  o.is_robot = false;
  o.position_m = {2.0, -0.5};
  o.velocity_mps = {0.1, 0.2};
  o.radius_m = 0.15;
  o.distance_m = 2.06;
  o.bearing_rad = -0.245;
  o.in_view = true;
  o.box_x_px = 10;
  o.box_y_px = 20;
  o.box_width_px = 30;
  o.box_height_px = 40;
  o.visible_fraction = 0.625;
  truth.obstacles = {o, GroundTruthObstacle{}};
  const cuefusion_msgs::SimTruth decoded = throughTheWire(makeSimTruth(2, source));
  EXPECT_EQ(decoded.robot_id, 2);
  EXPECT_EQ(decoded.cycle, 9);
  Blackboard target;
  applySimTruth(decoded, target);
  const GroundTruth& back = target.get<GroundTruth>();
  EXPECT_TRUE(back.valid);
  EXPECT_EQ(back.robot_pose.translation_m, truth.robot_pose.translation_m);
  EXPECT_EQ(back.robot_pose.rotation_rad, 0.75);
  ASSERT_EQ(back.obstacles.size(), 2U);
  const GroundTruthObstacle& b = back.obstacles[0];
  EXPECT_EQ(b.id, 3);
  EXPECT_FALSE(b.is_robot);
  EXPECT_EQ(b.position_m, o.position_m);
  EXPECT_EQ(b.velocity_mps, o.velocity_mps);
  EXPECT_EQ(b.radius_m, o.radius_m);
  EXPECT_EQ(b.distance_m, o.distance_m);
  EXPECT_EQ(b.bearing_rad, o.bearing_rad);
  EXPECT_TRUE(b.in_view);
  EXPECT_EQ(b.box_x_px, 10);
  EXPECT_EQ(b.box_y_px, 20);
  EXPECT_EQ(b.box_width_px, 30);
  EXPECT_EQ(b.box_height_px, 40);
  EXPECT_EQ(b.visible_fraction, 0.625);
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

/// A log of `cycles` cycles, robot 0, with the truth valid when `with_truth`.
void writeLog(const std::string& path, int cycles, bool with_truth) {
  CycleLogWriter writer(path);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    Blackboard b;
    fill(b, cycle);
    b.get<GroundTruth>().valid = with_truth;
    writer.writeInputs(0, b);
    writer.writeOutputs(0, b);
  }
}

TEST(Messages, TheTruthIsLoggedBeforeTheInputsItBelongsTo) {
  const auto path = tempPath("truth.lcmlog");
  writeLog(path, 2, true);
  CycleLogReader reader(path);
  std::vector<std::size_t> kinds;  // variant index of each event
  while (auto event = reader.next()) kinds.push_back(event->index());
  const std::size_t truth = 3;
  const std::size_t inputs = 1;
  const std::size_t walk = 2;
  EXPECT_EQ(kinds, (std::vector<std::size_t>{truth, inputs, walk, truth, inputs, walk}));
  const auto without = tempPath("no_truth.lcmlog");
  writeLog(without, 2, false);  // a real robot's log: no truth at all
  CycleLogReader plain(without);
  kinds.clear();
  while (auto event = plain.next()) kinds.push_back(event->index());
  EXPECT_EQ(kinds, (std::vector<std::size_t>{inputs, walk, inputs, walk}));
  std::filesystem::remove(path);
  std::filesystem::remove(without);
}

TEST(Messages, TheActivationRecordIsLoggedAfterTheMotionOutput) {
  const auto path = tempPath("activation.lcmlog");
  {
    CycleLogWriter writer(path);
    Blackboard b;
    fill(b, 6);
    b.get<ActivationGraph>().options = {{"SafeNavigateTo", "walking", 0, 1.5, 0.25},
                                        {"HeadScan", "glance_left", 1, 3.0, 0.125}};
    writer.writeOutputs(0, b);
  }
  CycleLogReader reader(path);
  auto walk = reader.next();
  ASSERT_TRUE(walk && std::holds_alternative<cuefusion_msgs::WalkCommand>(*walk));
  auto record = reader.next();
  ASSERT_TRUE(record && std::holds_alternative<cuefusion_msgs::BehaviorActivation>(*record));
  const auto& m = std::get<cuefusion_msgs::BehaviorActivation>(*record);
  EXPECT_EQ(m.cycle, 6);
  ASSERT_EQ(m.options.size(), 2U);
  EXPECT_EQ(m.options[1].option, "HeadScan");
  EXPECT_EQ(m.options[1].state, "glance_left");
  EXPECT_EQ(m.options[1].depth, 1);
  EXPECT_EQ(m.options[1].option_time_s, 3.0);
  EXPECT_EQ(m.options[1].state_time_s, 0.125);
  EXPECT_FALSE(reader.next().has_value());
  std::filesystem::remove(path);
}

TEST(Messages, ALogCutOffMidEventIsReadUpToItsLastCompleteEvent) {
  const auto path = tempPath("cut.lcmlog");
  writeLog(path, 3, false);
  {
    CycleLogReader whole(path);
    while (whole.next()) {
    }
    EXPECT_EQ(whole.events(), 6);
    EXPECT_EQ(whole.trailingBytes(), 0);
  }
  const auto size = static_cast<long>(std::filesystem::file_size(path));
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(size - 5));
  CycleLogReader reader(path);
  int inputs = 0;
  int walks = 0;
  while (auto event = reader.next()) {
    inputs += std::holds_alternative<cuefusion_msgs::FrameInputs>(*event) ? 1 : 0;
    walks += std::holds_alternative<cuefusion_msgs::WalkCommand>(*event) ? 1 : 0;
  }
  EXPECT_EQ(inputs, 3);
  EXPECT_EQ(walks, 2);  // the last one is cut
  EXPECT_EQ(reader.events(), 5);
  EXPECT_GT(reader.trailingBytes(), 0);
  EXPECT_LT(reader.trailingBytes(), size / 3);  // at most the cut event
  std::filesystem::remove(path);
}

TEST(Messages, BytesThatAreNoLogAreNoEventsAndAllTrailing) {
  const auto path = tempPath("noise.lcmlog");
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>((i * 37 + 11) % 251));
  }
  CycleLogReader reader(path);
  EXPECT_FALSE(reader.next().has_value());
  EXPECT_EQ(reader.events(), 0);
  EXPECT_EQ(reader.trailingBytes(), 4096);
  std::filesystem::remove(path);
}

TEST(Messages, MissingLogIsAClearError) {
  EXPECT_THROW(CycleLogReader("/nonexistent/dir/log.lcmlog"), Error);
}

/// A cognition of one toy walker (registered below) with its boundary, behind an LCM server
/// on memq://, and the sensor side's client to it.
struct MemqRobotLink {
  MemqRobotLink(const std::string& boundary, const std::string& walker, int robot_id)
      : cognition(configured(config, boundary, walker), robot_id),
        server(lcm, cognition, robot_id),
        client(lcm, robot_id) {}
  static ConfigPaths configured(const test::TempConfig& config, const std::string& boundary,
                                const std::string& walker) {
    config.write("Default/modules.yaml",
                 "boundary: [" + boundary + "]\nproviders:\n  WalkRequest: " + walker + "\n");
    return config.paths();
  }
  test::TempConfig config;
  Cognition cognition;
  lcm::LCM lcm{"memq://"};
  LcmRobotServer server;
  LcmRobotClient client;
};

TEST(Messages, TheRobotSideRunsWithTheTruthSentBesideTheInputsAndOnceACycle) {
  MemqRobotLink link("GroundTruth", "LinkToyTruthWalker", 5);
  LcmRobotServer& server = link.server;
  LcmRobotClient& client = link.client;
  Blackboard sensors;
  fill(sensors, 0);
  sensors.get<GroundTruth>().valid = true;
  sensors.get<GroundTruth>().robot_pose.translation_m = {1.25, 0.0};
  const auto truth = makeSimTruth(5, sensors);
  auto answer = client.exchange(makeFrameInputs(5, sensors), 1000, &truth);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->vy_mps, 1.25);  // the truth arrived with its inputs
  EXPECT_EQ(answer->vx_mps, 1.0);
  // The same cycle again (a sensor side that resent it): the same answer, not a second run.
  answer = client.exchange(makeFrameInputs(5, sensors), 1000, &truth);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->vx_mps, 1.0);
  EXPECT_EQ(server.repeatedInputs(), 1);
  // The next cycle without a truth: GroundTruth is invalid, not the last one kept.
  fill(sensors, 1);
  answer = client.exchange(makeFrameInputs(5, sensors), 1000);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->vy_mps, 0.0);
  EXPECT_EQ(answer->vx_mps, 2.0);
  EXPECT_EQ(server.cycles(), 2);
  EXPECT_EQ(server.cyclesWithTruth(), 1);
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

/// Walks sideways at the true robot x per second (0 without a valid truth), and counts its
/// cycles in vx: what the robot side knew of the simulator's truth, and how often it ran.
class LinkToyTruthWalker : public Module<> {
 public:
  Requires<GroundTruth> truth{this};
  Provides<WalkRequest> walk{this};
  void update(WalkRequest& out) {
    out.vy_mps = truth->valid ? truth->robot_pose.translation_m.x() : 0.0;
    out.vx_mps = ++runs_;
  }

 private:
  int runs_ = 0;
};
CUEFUSION_MODULE(LinkToyTruthWalker, "Test")

namespace {

TEST(Messages, RemoteCognitionAnswersEachCycleOverLcm) {
  MemqRobotLink link("SonarData", "LinkToyWalker", 4);
  LcmRobotServer& server = link.server;
  LcmRobotClient& client = link.client;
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
