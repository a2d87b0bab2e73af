// ParameterDeclarations: one declaration loads a file, checks it and documents it. A small
// component's declarations are rendered and compared with the file written out by hand, loaded
// back, and fed bad files whose errors name the key.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "kestrel/common/parameter_docs.hpp"
#include "kestrel/common/parameters.hpp"

namespace kestrel {
namespace {

enum class Mode { kFast, kSafe };

struct Example {
  double speed_mps = 2.5;
  double turn_rad = M_PI / 2;  // the file holds degrees
  int retries = 3;
  uint16_t port = 14540;
  bool enabled = true;
  std::string name = "uav1";
  Mode mode = Mode::kSafe;
  std::vector<double> origin_m = {0.0, 0.0, 1.5};
  double min_z_m = 0.5, max_z_m = 2.0;
  double band_m = 0.0;  // derived: max_z_m - min_z_m
};

void declare(ParameterDeclarations& d, Example& e) {
  d.title("example: a component's parameters", {"second line"});
  d.number("speed_mps", &e.speed_mps, {0.1, 20}, "m/s", "speed limit");
  d.section("motion", "how it moves");
  d.scaled_number("motion.turn_deg", &e.turn_rad, M_PI / 180.0, {0, 180}, "deg", "largest turn");
  d.choice("motion.mode", &e.mode, {{"fast", Mode::kFast}, {"safe", Mode::kSafe}}, "fast or safe");
  d.numbers("motion.origin_m", &e.origin_m, 3, {}, "m", "where it starts");
  d.number("motion.band.min_z_m", &e.min_z_m, {-10, 10}, "m", "floor");
  d.number("motion.band.max_z_m", &e.max_z_m, {-10, 10}, "m", "ceiling");
  d.rule("motion.band.min_z_m", [&e] { return e.min_z_m < e.max_z_m; }, "must be below motion.band.max_z_m");
  d.derive([&e] { e.band_m = e.max_z_m - e.min_z_m; });
  d.section("link", "");
  d.integer("link.retries", &e.retries, {0, 10}, "", "attempts");
  d.integer_as("link.port", &e.port, {1, 65535}, "", "UDP port");
  d.flag("link.enabled", &e.enabled, "false: no link");
  d.text("link.name", &e.name, "vehicle name");
}

ParameterDocs docs() { return declared_docs<Example>("example", declare); }

Example load(const std::string& yaml) {
  return load_declared<Example>(Config::from_string(yaml, "example.yaml"), declare);
}

// The file as a person would write it from the declarations above.
const char* kExpectedYaml =
    "# example: a component's parameters\n"
    "# second line\n"
    "# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys\n"
    "# are refused, and each comment is the key's meaning, unit and accepted range.\n"
    "\n"
    "speed_mps: 2.5                  # speed limit, m/s; range [0.1, 20]\n"
    "\n"
    "motion:                         # how it moves\n"
    "  turn_deg: 90.0                # largest turn, deg; range [0, 180]\n"
    "  mode: safe                    # fast or safe; one of fast, safe\n"
    "  origin_m: [0.0, 0.0, 1.5]     # where it starts, m\n"
    "  band:\n"
    "    min_z_m: 0.5                # floor, m; range [-10, 10]\n"
    "    max_z_m: 2.0                # ceiling, m; range [-10, 10]\n"
    "\n"
    "link:\n"
    "  retries: 3                    # attempts; range [0, 10]\n"
    "  port: 14540                   # UDP port; range [1, 65535]\n"
    "  enabled: true                 # false: no link\n"
    "  name: uav1                    # vehicle name\n";

TEST(Parameters, RendersTheShippedFileFromTheDeclarations) { EXPECT_EQ(render_parameters_yaml(docs()), kExpectedYaml); }

TEST(Parameters, TheRenderedFileLoadsBackToTheDefaults) {
  const Example e = load(render_parameters_yaml(docs()));
  EXPECT_DOUBLE_EQ(e.speed_mps, 2.5);
  EXPECT_NEAR(e.turn_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(e.mode, Mode::kSafe);
  EXPECT_EQ(e.origin_m, (std::vector<double>{0.0, 0.0, 1.5}));
  EXPECT_EQ(e.retries, 3);
  EXPECT_EQ(e.port, 14540);
  EXPECT_TRUE(e.enabled);
  EXPECT_EQ(e.name, "uav1");
  EXPECT_DOUBLE_EQ(e.band_m, 1.5);  // derived after loading
}

TEST(Parameters, TheDefaultsComeWithTheirDerivedValues) {
  const Example e = declared_defaults<Example>("example", declare);
  EXPECT_DOUBLE_EQ(e.speed_mps, 2.5);
  EXPECT_DOUBLE_EQ(e.band_m, 1.5);  // 2.0 - 0.5, derived; the field's initializer is 0
}

TEST(Parameters, LoadsOtherValuesWithTheirConversions) {
  std::string yaml = render_parameters_yaml(docs());
  yaml.replace(yaml.find("turn_deg: 90.0"), 14, "turn_deg: 45.0");
  yaml.replace(yaml.find("mode: safe"), 10, "mode: fast");
  yaml.replace(yaml.find("max_z_m: 2.0"), 12, "max_z_m: 3.0");
  const Example e = load(yaml);
  EXPECT_NEAR(e.turn_rad, M_PI / 4, 1e-12);
  EXPECT_EQ(e.mode, Mode::kFast);
  EXPECT_DOUBLE_EQ(e.band_m, 2.5);
}

void expect_error(std::string yaml, const std::string& from, const std::string& to, const std::string& message) {
  const auto at = yaml.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  yaml.replace(at, from.size(), to);
  try {
    load(yaml);
    ADD_FAILURE() << "no error for " << to;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(Parameters, BadValuesStopLoadingNamingTheKey) {
  const std::string yaml = render_parameters_yaml(docs());
  expect_error(yaml, "speed_mps: 2.5", "speed_mps: 30.0", "example.yaml: key 'speed_mps'");
  expect_error(yaml, "mode: safe", "mode: reckless", "key 'motion.mode'");
  expect_error(yaml, "port: 14540", "port: 70000", "key 'link.port'");
  expect_error(yaml, "origin_m: [0.0, 0.0, 1.5]", "origin_m: [0.0, 1.5]", "key 'motion.origin_m'");
  expect_error(yaml, "enabled: true", "enabled: maybe", "key 'link.enabled'");
  // A rule across keys names its key and says what must hold.
  expect_error(yaml, "min_z_m: 0.5", "min_z_m: 2.5",
               "example.yaml: key 'motion.band.min_z_m': must be below motion.band.max_z_m");
}

// Integers are read as 64-bit values and bounded by the range and by the field's type: a 32-bit
// seed takes its whole range, and nothing wraps around in a narrower field.
TEST(Parameters, IntegersHoldTheirFieldsWholeRangeAndNothingBeyond) {
  struct Ints {
    uint32_t seed = 0;
    uint16_t port = 1;
    int count = 0;
  };
  const auto load_ints = [](const std::string& yaml) {
    Ints i;
    ParameterDeclarations d = ParameterDeclarations::loading(Config::from_string(yaml, "ints.yaml"));
    d.integer_as("seed", &i.seed, {0, 4294967295.0}, "", "");
    d.integer_as("port", &i.port, {}, "", "");
    d.integer("count", &i.count, {-5}, "", "");
    d.finish();
    return i;
  };
  const auto error = [&](const std::string& yaml) {
    try {
      load_ints(yaml);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const Ints top = load_ints("seed: 4294967295\nport: 65535\ncount: 2147483647\n");
  EXPECT_EQ(top.seed, 4294967295u);
  EXPECT_EQ(top.port, 65535);
  EXPECT_EQ(top.count, 2147483647);
  EXPECT_EQ(load_ints("seed: 0\nport: 0\ncount: -5\n").count, -5);
  EXPECT_EQ(error("seed: 4294967296\nport: 1\ncount: 0\n"),
            "ints.yaml: key 'seed': expected an integer in [0, 4294967295], got 4294967296");
  EXPECT_EQ(error("seed: -1\nport: 1\ncount: 0\n"),
            "ints.yaml: key 'seed': expected an integer in [0, 4294967295], got -1");
  // No range given: the type's own (65536 would wrap to 0 in a uint16_t).
  EXPECT_EQ(error("seed: 1\nport: 65536\ncount: 0\n"),
            "ints.yaml: key 'port': expected an integer in [0, 65535], got 65536");
  EXPECT_EQ(error("seed: 1\nport: 1\ncount: 2147483648\n"),
            "ints.yaml: key 'count': expected an integer in [-5, 2147483647], got 2147483648");
  EXPECT_EQ(error("seed: 1\nport: 1\ncount: 2.5\n"), "ints.yaml: key 'count': expected integer, got '2.5'");
}

TEST(Parameters, TheReadmeTableListsEveryKeyAndRule) {
  const std::string md = render_parameters_markdown(docs());
  EXPECT_EQ(md.rfind(kParametersBeginMarker, 0), 0u);
  EXPECT_NE(md.find("| `motion.turn_deg` | `90.0` | deg | [0, 180] | largest turn |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `motion.mode` | `safe` |  | one of fast, safe | fast or safe |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **`motion`** | | | | how it moves |"), std::string::npos) << md;
  EXPECT_NE(md.find("- `motion.band.min_z_m` must be below motion.band.max_z_m"), std::string::npos) << md;
  EXPECT_NE(md.find(kParametersEndMarker), std::string::npos);
}

// A conversion leaves its error in the last bits: 60 degrees in radians and back is
// 59.999999999999993; the file says 60.0, and loading it gives the field's value again.
TEST(Parameters, AScaledDefaultIsWrittenAsItWasMeant) {
  double rate_rad = 60.0 * (M_PI / 180.0);
  const double initial = rate_rad;
  ParameterDeclarations d = ParameterDeclarations::describing("scaled");
  d.scaled_number("rate_deg", &rate_rad, M_PI / 180.0, {1, 1000}, "deg/s", "");
  EXPECT_EQ(d.finish().entries.at(0).default_yaml, "60.0");

  ParameterDeclarations l = ParameterDeclarations::loading(Config::from_string("rate_deg: 60.0", "scaled.yaml"));
  double loaded = 0.0;
  l.scaled_number("rate_deg", &loaded, M_PI / 180.0, {1, 1000}, "deg/s", "");
  EXPECT_EQ(loaded, initial);
}

// A fixed-size field that is not a std::vector: described from its elements, loaded into them,
// its length and each element checked.
TEST(Parameters, FixedSizeListsInOtherContainers) {
  std::array<double, 3> corner = {1.0, -2.5, 0.0};
  ParameterDeclarations d = ParameterDeclarations::describing("fixed");
  d.numbers_as("corner_m", &corner, {-10, 10}, "m", "a corner");
  const ParameterDoc& e = d.finish().entries.at(0);
  EXPECT_EQ(e.default_yaml, "[1.0, -2.5, 0.0]");
  EXPECT_EQ(e.type, "list of 3 numbers");
  EXPECT_EQ(e.range, "each in [-10, 10]");
  EXPECT_EQ(corner, (std::array<double, 3>{1.0, -2.5, 0.0}));

  auto load_corner = [](const std::string& yaml) {
    std::array<double, 3> c = {0.0, 0.0, 0.0};
    ParameterDeclarations l = ParameterDeclarations::loading(Config::from_string(yaml, "fixed.yaml"));
    l.numbers_as("corner_m", &c, {-10, 10}, "m", "a corner");
    l.finish();
    return c;
  };
  EXPECT_EQ(load_corner("corner_m: [3, 4, -5]"), (std::array<double, 3>{3.0, 4.0, -5.0}));
  EXPECT_THROW(load_corner("corner_m: [3, 4]"), ConfigError);
  EXPECT_THROW(load_corner("corner_m: [3, 4, 11]"), ConfigError);
}

TEST(Parameters, DeclarationMistakesAreProgrammingErrors) {
  struct Twice {
    double a = 1.0;
  };
  Twice t;
  ParameterDeclarations d = ParameterDeclarations::describing("twice");
  d.number("a", &t.a, {}, "", "");
  EXPECT_THROW(d.number("a", &t.a, {}, "", ""), std::logic_error);

  // Keys of one map declared apart cannot be written as one YAML file.
  ParameterDeclarations split = ParameterDeclarations::describing("split");
  split.number("x.a", &t.a, {}, "", "");
  split.number("y.b", &t.a, {}, "", "");
  split.number("x.c", &t.a, {}, "", "");
  EXPECT_THROW(render_parameters_yaml(split.finish()), std::logic_error);

  Mode m = static_cast<Mode>(7);
  ParameterDeclarations words = ParameterDeclarations::describing("words");
  EXPECT_THROW(words.choice("m", &m, {{"fast", Mode::kFast}}, ""), std::logic_error);
}

}  // namespace
}  // namespace kestrel
