// What play accepts and refuses (each refusal naming the channel record's offset), its timeline,
// and bag info's text for a file whose contents are known.
#include <gtest/gtest.h>

#include "kestrel/recording/bag_info.hpp"
#include "kestrel/recording/mcap_writer.hpp"
#include "kestrel/recording/playback.hpp"
#include "test_files.hpp"

namespace kestrel::recording {
namespace {

const std::vector<RegistryTopic> kRegistry = {
    {"vehicle/odometry", "nav_msgs/msg/Odometry", {false, false, 5}},
    {"map/local", "kestrel_msgs/msg/LocalMap", {false, false, 1}},
    {"planner/goal", "geometry_msgs/msg/PoseStamped", {true, true, 1}},
};

struct Built {
  std::string path;
};

// Channels of every kind, one message each (1 s apart), ten more on the odometry.
Built build(const std::string& name, bool second_vehicle = false) {
  Built b{test::fresh_dir(name) + "/f.mcap"};
  McapWriterOptions o;
  o.compression = Compression::None;
  McapWriter w(b.path, o);
  const uint16_t odom = w.add_schema("nav_msgs/msg/Odometry", "ros2msg", "...");
  const uint16_t map = w.add_schema("kestrel_msgs::msg::LocalMap", "omgidl", "...");
  const uint16_t proto = w.add_schema("foo.Bar", "protobuf", "...");
  struct C {
    std::string topic;
    uint16_t schema;
    std::string encoding;
    std::map<std::string, std::string> meta;
  };
  std::vector<C> cs = {
      {"/uav1/vehicle/odometry", odom, "cdr", {{"offered_qos_profiles", offered_qos_profiles_yaml({true, true, 3})}}},
      {"/uav1/map/local", map, "cdr", {}},
      {"/tf", odom, "cdr", {}},
      {"/uav1/planner/goal", odom, "cdr", {}},  // the wrong type for the goal
      {"/uav1/vehicle/odometry_json", odom, "json", {}},
      {"/uav1/map/local_proto", proto, "cdr", {}},
  };
  if (second_vehicle) cs.push_back({"/uav2/vehicle/odometry", odom, "cdr", {}});
  const std::vector<uint8_t> data = {0, 1, 0, 0};
  uint64_t t = 1'000'000'000'000ull;
  for (const auto& c : cs) {
    const uint16_t id = w.add_channel(c.schema, c.topic, c.encoding, c.meta);
    w.write(id, 0, t, t, data.data(), data.size());
    t += 1'000'000'000ull;
  }
  for (int i = 0; i < 10; ++i) w.write(1, 0, t + i, t + i, data.data(), data.size());
  w.close();
  return b;
}

bool has(const std::vector<std::string>& problems, const std::string& text) {
  for (const auto& p : problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

// The offset a problem names must hold that channel's Channel record (opcode 0x04, its id).
void expect_names_channel_record(const std::string& path, const std::string& problem, uint16_t id) {
  const std::string prefix = path + ": offset ";
  ASSERT_EQ(problem.rfind(prefix, 0), 0u) << problem;
  const uint64_t offset = std::stoull(problem.substr(prefix.size()));
  const auto bytes = test::read_file(path);
  ASSERT_LT(offset + 11, bytes.size());
  EXPECT_EQ(bytes[offset], 0x04) << problem;
  EXPECT_EQ(bytes[offset + 9] | (bytes[offset + 10] << 8), id) << problem;
}

TEST(PlayPlan, RefusesEveryUnplayableChannelNamingItsOffset) {
  const Built b = build("plan_all");
  McapReader r(b.path);
  const PlayPlan plan = plan_playback(r, kRegistry, {}, {});
  ASSERT_EQ(plan.problems.size(), 4u);
  EXPECT_NE(plan.problems[0].find(": channel 3 (/tf): not a topic of Kestrel's registry"), std::string::npos);
  expect_names_channel_record(b.path, plan.problems[0], 3);
  EXPECT_NE(plan.problems[1].find(": channel 4 (/uav1/planner/goal): recorded as nav_msgs/msg/Odometry, but the "
                                  "registry's type of planner/goal is geometry_msgs/msg/PoseStamped"),
            std::string::npos);
  expect_names_channel_record(b.path, plan.problems[1], 4);
  EXPECT_NE(plan.problems[2].find("(/uav1/vehicle/odometry_json): not a topic of Kestrel's registry"), std::string::npos);
  expect_names_channel_record(b.path, plan.problems[3], 6);
  ASSERT_EQ(plan.channels.size(), 2u);
  EXPECT_EQ(plan.vehicle, "uav1");
}

TEST(PlayPlan, UnknownEncodingsAreRefused) {
  const Built b = build("plan_enc");
  McapReader r(b.path);
  std::vector<RegistryTopic> registry = kRegistry;
  registry.push_back({"vehicle/odometry_json", "nav_msgs/msg/Odometry", {}});
  registry.push_back({"map/local_proto", "foo.Bar", {}});
  const PlayPlan plan = plan_playback(r, registry, {"vehicle/odometry_json", "map/local_proto"}, {});
  EXPECT_TRUE(has(plan.problems, "(/uav1/vehicle/odometry_json): message encoding 'json': only cdr can be published"));
  EXPECT_TRUE(has(plan.problems, "(/uav1/map/local_proto): unknown schema encoding 'protobuf' (known: ros2msg, "
                                 "ros2idl, omgidl)"));
  EXPECT_TRUE(plan.channels.empty());
}

TEST(PlayPlan, SelectedTopicsPlayWithTheirRecordedQos) {
  const Built b = build("plan_sel");
  McapReader r(b.path);
  PlayPlan plan = plan_playback(r, kRegistry, {"vehicle/odometry", "/uav1/map/local"}, {});
  EXPECT_TRUE(plan.problems.empty()) << plan.problems.front();
  ASSERT_EQ(plan.channels.size(), 2u);
  EXPECT_EQ(plan.channels[0].name, "vehicle/odometry");
  EXPECT_TRUE(plan.channels[0].qos_recorded);
  EXPECT_TRUE(plan.channels[0].qos.reliable);  // recorded, not the registry's best effort
  EXPECT_EQ(plan.channels[0].qos.depth, 3);
  EXPECT_EQ(plan.channels[1].name, "map/local");  // omgidl's pkg::msg::Name matches the registry
  EXPECT_FALSE(plan.channels[1].qos_recorded);
  plan = plan_playback(r, kRegistry, {"vehicle/odometry", "map/local"}, {"map/local"});
  EXPECT_EQ(plan.channels.size(), 1u);
  plan = plan_playback(r, kRegistry, {"sim/truth"}, {});
  EXPECT_TRUE(has(plan.problems, "no channel sim/truth in the recording"));
  plan = plan_playback(r, kRegistry, {}, {"/tf", "planner/goal", "vehicle/odometry_json", "map/local_proto"});
  EXPECT_TRUE(plan.problems.empty()) << plan.problems.front();
}

TEST(PlayPlan, OneVehiclePerPlayback) {
  const Built b = build("plan_two", true);
  McapReader r(b.path);
  const PlayPlan plan = plan_playback(r, kRegistry, {"vehicle/odometry"}, {});
  EXPECT_TRUE(has(plan.problems, "channels of several vehicles (uav1, uav2): play one with --topics"));
  EXPECT_TRUE(plan_playback(r, kRegistry, {"/uav2/vehicle/odometry"}, {}).problems.empty());
}

TEST(PlaybackTimeline, DueTimesScaleWithTheRate) {
  const PlaybackTimeline t{10'000'000'000ull, 2.0};
  EXPECT_DOUBLE_EQ(t.due_s(10'000'000'000ull), 0.0);
  EXPECT_DOUBLE_EQ(t.due_s(9'000'000'000ull), 0.0);  // before the start: at once
  EXPECT_DOUBLE_EQ(t.due_s(13'000'000'000ull), 1.5);
  EXPECT_EQ(t.recorded_ns(1.5), 13'000'000'000ull);
}

TEST(BagInfo, SaysWhatTheFileHolds) {
  const Built b = build("info");
  McapReader r(b.path);
  const std::string text = bag_info_text(r);
  // 16 messages from t0 to t0 + 6 s + 9 ns; the odometry has 11 of them.
  EXPECT_NE(text.find("Duration:          6.000000009s\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Start:             1970-01-01 00:16:40.000000000 UTC (1000.000000000)\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("Messages:          16\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Topic information: Topic: /uav1/vehicle/odometry | Type: nav_msgs/msg/Odometry | Count: 11 | "
                      "Rate: 1.8 Hz | Serialization Format: cdr | Schema: ros2msg\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Schemas:           3 (omgidl, protobuf, ros2msg)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Index:             summary with chunk indexes and statistics\n"), std::string::npos) << text;
  EXPECT_EQ(human_bytes(17), "17 B");
  EXPECT_EQ(human_bytes(1536), "1.5 KiB");
  EXPECT_EQ(human_bytes(3u << 20), "3.0 MiB");
}

}  // namespace
}  // namespace kestrel::recording
