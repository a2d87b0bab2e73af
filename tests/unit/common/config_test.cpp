#include "kestrel/common/config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using kestrel::Config;
using kestrel::ConfigError;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

namespace {

const char* kYaml = R"(
rate_hz: 30
cluster:
  eps_m: 0.25
  min_points: 8
name: uav1
enabled: true
offset: [0.1, 0.0, -0.05]
obstacles:
  - {kind: box, size: [1, 2, 3]}
  - {kind: cylinder, radius: 0.5}
)";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, ReadsTypedValuesByDottedPath) {
  Config c = Config::from_string(kYaml, "test.yaml");
  EXPECT_EQ(c.get<int>("rate_hz"), 30);
  EXPECT_DOUBLE_EQ(c.get<double>("cluster.eps_m"), 0.25);
  EXPECT_EQ(c.child("cluster").get<int>("min_points"), 8);
  EXPECT_EQ(c.get<std::string>("name"), "uav1");
  EXPECT_TRUE(c.get<bool>("enabled"));
  EXPECT_EQ(c.get_doubles("offset", 3), (std::vector<double>{0.1, 0.0, -0.05}));
  auto obstacles = c.list("obstacles");
  ASSERT_EQ(obstacles.size(), 2u);
  EXPECT_EQ(obstacles[0].get<std::string>("kind"), "box");
  EXPECT_EQ(obstacles[0].get<std::vector<double>>("size").size(), 3u);
  EXPECT_EQ(obstacles[1].get<std::string>("kind"), "cylinder");
  EXPECT_DOUBLE_EQ(obstacles[1].get<double>("radius"), 0.5);
  EXPECT_NO_THROW(c.finish());
}

TEST(Config, MissingKeyNamesFileKeyAndType) {
  Config c = Config::from_string(kYaml, "config/perception.yaml");
  EXPECT_EQ(error_of([&] { c.get<double>("cluster.epsilon_m"); }),
            "config/perception.yaml: missing key 'cluster.epsilon_m' (expected double)");
}

TEST(Config, IllTypedKeyNamesExpectedTypeAndValue) {
  Config c = Config::from_string("a: abc\nb: 1.5\nc: [1, x]\nd: maybe\n", "f.yaml");
  EXPECT_EQ(error_of([&] { c.get<double>("a"); }), "f.yaml: key 'a': expected double, got 'abc'");
  EXPECT_EQ(error_of([&] { c.get<int>("b"); }), "f.yaml: key 'b': expected integer, got '1.5'");
  EXPECT_EQ(error_of([&] { c.get<std::vector<double>>("c"); }), "f.yaml: key 'c': expected list of doubles, got a list");
  EXPECT_EQ(error_of([&] { c.get<bool>("d"); }), "f.yaml: key 'd': expected bool (true/false), got 'maybe'");
}

TEST(Config, UnknownKeyIsReportedByFinish) {
  Config c = Config::from_string("rate_hz: 30\ncluster: {eps_m: 0.2, min_pts: 3}\n", "f.yaml");
  c.get<int>("rate_hz");
  c.get<double>("cluster.eps_m");
  EXPECT_EQ(error_of([&] { c.finish(); }), "f.yaml: unknown key 'cluster.min_pts'");
}

TEST(Config, UnknownKeyInsideAListElement) {
  Config c = Config::from_string("obstacles:\n  - {kind: box, colour: red}\n", "s.yaml");
  for (auto& o : c.list("obstacles")) o.get<std::string>("kind");
  EXPECT_EQ(error_of([&] { c.finish(); }), "s.yaml: unknown key 'obstacles[0].colour'");
}

TEST(Config, RangeAndChoiceChecks) {
  Config c = Config::from_string("r: -1\nmode: fast\n", "f.yaml");
  EXPECT_THAT(error_of([&] { c.get_double("r", 0.0, 10.0); }),
              HasSubstr("f.yaml: key 'r': expected a double in [0, 10], got -1"));
  EXPECT_EQ(error_of([&] { c.get_choice("mode", {"px4", "ardupilot"}); }),
            "f.yaml: key 'mode': expected one of px4, ardupilot, got 'fast'");
}

TEST(Config, OverrideReplacesAnExistingKeyOnly) {
  Config c = Config::from_string(kYaml, "p.yaml");
  c.apply_override("cluster.eps_m=0.4");
  EXPECT_DOUBLE_EQ(c.get<double>("cluster.eps_m"), 0.4);
  c.apply_override("offset=[1, 2, 3]");
  EXPECT_EQ(c.get_doubles("offset", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(error_of([&] { c.apply_override("cluster.eps=0.4"); }), "--set cluster.eps: unknown key (not in p.yaml)");
  EXPECT_EQ(error_of([&] { c.apply_override("noequals"); }), "--set noequals: expected key=value");
  c.apply_override("rate_hz=fast");
  EXPECT_EQ(error_of([&] { c.get<int>("rate_hz"); }), "p.yaml: key 'rate_hz': expected integer, got 'fast'");
}

TEST(Config, MissingAndMalformedFiles) {
  EXPECT_EQ(error_of([] { Config::from_file("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot read the file (missing or unreadable)");
  EXPECT_THAT(error_of([] { Config::from_string("a: [1, 2\n", "bad.yaml"); }),
              MatchesRegex("bad.yaml: not valid YAML at line [0-9]+: .*"));
  EXPECT_EQ(error_of([] { Config::from_string("- 1\n- 2\n", "list.yaml"); }),
            "list.yaml: expected a map of keys at the top level");
}

TEST(Config, NonFiniteNumbersAreRejected) {
  Config c = Config::from_string("a: .nan\nb: .inf\n", "f.yaml");
  EXPECT_EQ(error_of([&] { c.get<double>("a"); }), "f.yaml: key 'a': expected double, got '.nan'");
  EXPECT_EQ(error_of([&] { c.get<double>("b"); }), "f.yaml: key 'b': expected double, got '.inf'");
}

TEST(Config, MarkUsedCoversASubtree) {
  Config c = Config::from_string("a: 1\nraw: {x: 1, y: {z: 2}}\n", "f.yaml");
  c.get<int>("a");
  c.mark_used("raw");
  EXPECT_NO_THROW(c.finish());
}
