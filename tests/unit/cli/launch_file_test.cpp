#include "kestrel/cli/launch_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "kestrel/common/config.hpp"

using kestrel::cli::load_launch_file;
using ::testing::HasSubstr;

namespace {
std::string write_file(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const kestrel::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(LaunchFile, SubstitutesArgsAndBuiltins) {
  auto path = write_file("l1.yaml", R"(
description: test
args: {scenario: crossing, seed: 3}
env: {A: "1"}
processes:
  - name: sim
    command: [kestrel-sim, --set, "scenario=${scenario}", "${config_dir}/sim.yaml"]
    env: {B: "${seed}"}
  - name: tool
    command: [/bin/true]
    required: false
    exit_with: true
    delay_s: 0.5
)");
  auto f = load_launch_file(path, {{"seed", "9"}}, "/cfg", "/bin");
  ASSERT_EQ(f.processes.size(), 2u);
  EXPECT_EQ(f.processes[0].command, (std::vector<std::string>{"kestrel-sim", "--set", "scenario=crossing", "/cfg/sim.yaml"}));
  EXPECT_TRUE(f.processes[0].required);
  EXPECT_EQ(f.processes[0].env.at("A"), "1");
  EXPECT_EQ(f.processes[0].env.at("B"), "9");
  EXPECT_FALSE(f.processes[1].required);
  EXPECT_TRUE(f.processes[1].exit_with);
  EXPECT_DOUBLE_EQ(f.processes[1].delay_s, 0.5);
}

TEST(LaunchFile, ErrorsNameTheFileAndKey) {
  auto p1 = write_file("l2.yaml", "processes:\n  - name: a\n    command: [x, \"${nope}\"]\n");
  EXPECT_EQ(error_of([&] { load_launch_file(p1, {}, "", ""); }),
            p1 + ": key 'processes[0].command': '${nope}' is not an argument of this launch file (add it under args)");
  auto p2 = write_file("l3.yaml", "processes:\n  - name: a\n    command: [x]\n    requird: true\n");
  EXPECT_EQ(error_of([&] { load_launch_file(p2, {}, "", ""); }), p2 + ": unknown key 'processes[0].requird'");
  EXPECT_EQ(error_of([&] { load_launch_file(p2, {{"seed", "1"}}, "", ""); }),
            "--arg seed: " + p2 + " has no such argument (it takes none)");
  auto p3 = write_file("l4.yaml", "processes:\n  - {name: a, command: [x]}\n  - {name: a, command: [y]}\n");
  EXPECT_EQ(error_of([&] { load_launch_file(p3, {}, "", ""); }), p3 + ": key 'processes[1].name': two processes are named 'a'");
  EXPECT_THAT(error_of([&] { load_launch_file("/nonexistent.yaml", {}, "", ""); }), HasSubstr("cannot read the file"));
}

TEST(LaunchFile, MissingBinaryIsNamedBeforeAnythingStarts) {
  auto path = write_file("l5.yaml", "processes:\n  - {name: ok, command: [sh, -c, 'true']}\n  - {name: gone, command: [kestrel-no-such-binary]}\n");
  auto f = load_launch_file(path, {}, "", "/nonexistent-bin");
  EXPECT_EQ(error_of([&] { kestrel::cli::resolve_binaries(&f, "/nonexistent-bin"); }),
            path + ": process 'gone': binary 'kestrel-no-such-binary' not found in /nonexistent-bin or PATH (is it built? run tools/setup)");
  EXPECT_EQ(f.processes[0].command[0].find('/'), 0u);  // sh was resolved to an absolute path
}

TEST(LaunchFile, EnabledReadyWhenAndStopLast) {
  auto path = write_file("l_rec.yaml", R"(
args: {record: "true"}
processes:
  - name: recorder
    command: [/bin/true]
    enabled: "${record}"
    ready_when: "recording"
    ready_timeout_s: 5
    stop_last: true
  - name: sim
    command: [/bin/true]
)");
  auto f = load_launch_file(path, {}, "/cfg", "/bin");
  ASSERT_EQ(f.processes.size(), 2u);
  EXPECT_EQ(f.processes[0].ready_when, "recording");
  EXPECT_DOUBLE_EQ(f.processes[0].ready_timeout_s, 5.0);
  EXPECT_TRUE(f.processes[0].stop_last);
  EXPECT_FALSE(f.processes[1].stop_last);
  f = load_launch_file(path, {{"record", "false"}}, "/cfg", "/bin");
  ASSERT_EQ(f.processes.size(), 1u);
  EXPECT_EQ(f.processes[0].name, "sim");
  EXPECT_THAT(error_of([&] { load_launch_file(path, {{"record", "maybe"}}, "/cfg", "/bin"); }),
              HasSubstr("l_rec.yaml: key 'processes[0].enabled': expected true or false, got 'maybe'"));
}
