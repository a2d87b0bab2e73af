// Schema texts as rosbag2 writes them (its own test fixtures, then Kestrel's types), and the QoS
// metadata in rosbag2's YAML.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "kestrel/recording/qos_metadata.hpp"
#include "kestrel/recording/ros2_schema.hpp"
#include "kestrel/runtime/topics.hpp"

namespace kestrel::recording {
namespace {

const std::string kSep = std::string(80, '=') + "\n";

DefinitionLookup from(const std::map<std::string, std::string>& files) {
  return [files](const std::string& name) -> std::optional<std::string> {
    auto it = files.find(name);
    if (it == files.end()) return std::nullopt;
    return it->second;
  };
}

// rosbag2_cpp's test_local_message_definition_source, can_find_msg_deps.
TEST(Ros2Schema, Ros2msgConcatenationMatchesRosbag2sOwnTest) {
  const auto files = from({{"rosbag2_test_msgdefs/ComplexMsg", "rosbag2_test_msgdefs/BasicMsg b\n"},
                           {"rosbag2_test_msgdefs/BasicMsg", "float32 c\n"}});
  EXPECT_EQ(concatenate_ros2msg("rosbag2_test_msgdefs/ComplexMsg", files),
            "rosbag2_test_msgdefs/BasicMsg b\n\n" + kSep + "MSG: rosbag2_test_msgdefs/BasicMsg\nfloat32 c\n");
}

// rosbag2_cpp's can_find_idl_deps.
TEST(Ros2Schema, Ros2idlConcatenationMatchesRosbag2sOwnTest) {
  const std::string complex =
      "#include \"rosbag2_test_msgdefs/msg/BasicIdl.idl\"\n\nmodule rosbag2_test_msgdefs {\n  module msg {\n"
      "    struct ComplexIdl {\n      rosbag2_test_msgdefs::msg::BasicIdl a;\n    };\n  };\n};\n";
  const std::string basic = "module rosbag2_test_msgdefs {\n  module msg {\n    struct BasicIdl {\n        float x;\n"
                            "    };\n  };\n};\n";
  const auto files = from({{"rosbag2_test_msgdefs/msg/ComplexIdl", complex}, {"rosbag2_test_msgdefs/msg/BasicIdl", basic}});
  EXPECT_EQ(concatenate_ros2idl("rosbag2_test_msgdefs/msg/ComplexIdl", files),
            kSep + "IDL: rosbag2_test_msgdefs/msg/ComplexIdl\n" + complex + "\n" + kSep +
                "IDL: rosbag2_test_msgdefs/msg/BasicIdl\n" + basic);
}

TEST(Ros2Schema, MissingDependencyIsNamed) {
  const auto files = from({{"p/A", "p/B b\n"}});
  try {
    concatenate_ros2msg("p/A", files);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "no .msg definition of p/B");
  }
}

std::string source_file(const std::string& rel) {
  std::ifstream f(std::string(KESTREL_SOURCE_DIR) + "/components/recording/ros2msg/" + rel);
  std::stringstream s;
  s << f.rdbuf();
  EXPECT_FALSE(s.str().empty()) << rel;
  return s.str();
}

TEST(Ros2Schema, ImageIsRos2JazzysTextWithHeaderAndTime) {
  const SchemaText s = schema_for("sensor_msgs/msg/Image");
  EXPECT_EQ(s.name, "sensor_msgs/msg/Image");
  EXPECT_EQ(s.encoding, "ros2msg");
  EXPECT_EQ(s.data, source_file("sensor_msgs/msg/Image.msg") + "\n" + kSep + "MSG: std_msgs/Header\n" +
                        source_file("std_msgs/msg/Header.msg") + "\n" + kSep + "MSG: builtin_interfaces/Time\n" +
                        source_file("builtin_interfaces/msg/Time.msg"));
}

std::vector<std::string> delimited(const std::string& text, const std::string& kind) {
  std::vector<std::string> names;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(kind, 0) == 0) names.push_back(line.substr(kind.size()));
  }
  return names;
}

TEST(Ros2Schema, OdometryDependenciesDepthFirstInSortedOrder) {
  const SchemaText s = schema_for("nav_msgs/msg/Odometry");
  EXPECT_EQ(s.encoding, "ros2msg");
  EXPECT_EQ(delimited(s.data, "MSG: "),
            (std::vector<std::string>{"geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose", "geometry_msgs/Point",
                                      "geometry_msgs/Quaternion", "geometry_msgs/TwistWithCovariance",
                                      "geometry_msgs/Twist", "geometry_msgs/Vector3", "std_msgs/Header",
                                      "builtin_interfaces/Time"}));
}

TEST(Ros2Schema, KestrelTypesAreRos2idlWithoutIncludeGuards) {
  const SchemaText s = schema_for("kestrel_msgs/msg/ObstacleArray");
  EXPECT_EQ(s.encoding, "ros2idl");
  EXPECT_EQ(s.data.rfind(kSep + "IDL: kestrel_msgs/msg/ObstacleArray\n", 0), 0u);
  EXPECT_EQ(delimited(s.data, "IDL: "),
            (std::vector<std::string>{"kestrel_msgs/msg/ObstacleArray", "kestrel_msgs/msg/Obstacle",
                                      "geometry_msgs/msg/Point", "geometry_msgs/msg/Quaternion",
                                      "geometry_msgs/msg/Vector3", "kestrel_msgs/msg/ObstacleFootprint",
                                      "builtin_interfaces/msg/Time", "std_msgs/msg/Header"}));
  EXPECT_EQ(s.data.find("#ifndef"), std::string::npos);
  EXPECT_EQ(s.data.find("#define"), std::string::npos);
  EXPECT_EQ(s.data.find("#endif"), std::string::npos);
  EXPECT_NE(s.data.find("#include \"kestrel_msgs/msg/Obstacle.idl\""), std::string::npos);
}

TEST(Ros2Schema, EveryRegistryTopicHasASchema) {
  for (const auto& t : runtime::all_topics()) {
    const SchemaText s = schema_for(t.ros_type_name);
    const bool standard = t.ros_type_name.rfind("kestrel_msgs/", 0) != 0;
    EXPECT_EQ(s.encoding, standard ? "ros2msg" : "ros2idl") << t.name;
  }
  EXPECT_THROW(schema_for("nope_msgs/msg/Nothing"), std::runtime_error);
}

TEST(Ros2Schema, StripsOnlyIncludeGuards) {
  EXPECT_EQ(strip_include_guards("#ifndef A\n#define A\n#include \"x.idl\"\nmodule m {};\n  #endif  // A\n"),
            "#include \"x.idl\"\nmodule m {};\n");
}

TEST(QosMetadata, Rosbag2sYamlForASensorTopic) {
  EXPECT_EQ(offered_qos_profiles_yaml({false, false, 5}),
            "- history: keep_last\n  depth: 5\n  reliability: best_effort\n  durability: volatile\n"
            "  deadline:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  liveliness: automatic\n"
            "  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  avoid_ros_namespace_conventions: false");
}

TEST(QosMetadata, ReadsBackNamesAndRosbag2sOlderIntegers) {
  std::string why;
  auto q = parse_offered_qos_profiles(offered_qos_profiles_yaml({true, true, 1}), &why);
  ASSERT_TRUE(q) << why;
  EXPECT_TRUE(q->reliable);
  EXPECT_TRUE(q->transient_local);
  EXPECT_EQ(q->depth, 1);
  // Humble's format (rosbag2 before version 9): reliability 2 = best effort, durability 2 = volatile.
  q = parse_offered_qos_profiles("- history: 3\n  depth: 0\n  reliability: 2\n  durability: 2\n", &why);
  ASSERT_TRUE(q) << why;
  EXPECT_FALSE(q->reliable);
  EXPECT_FALSE(q->transient_local);
  EXPECT_EQ(q->depth, 10);
  EXPECT_FALSE(parse_offered_qos_profiles("{not: a list}", &why));
  EXPECT_NE(why.find("not a list"), std::string::npos);
  EXPECT_FALSE(parse_offered_qos_profiles("- [unclosed", &why));
  EXPECT_NE(why.find("not valid YAML"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::recording
