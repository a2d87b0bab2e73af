// The supervisor with ordinary shell processes: exit codes, required deaths, prefixes, stopping.
// The children synchronise on conditions (a file another one made, a process gone), never on a
// sleep, and no duration is asserted: what is checked is who stopped, how and in which order
// (kestrel-bench-supervisor measures how long stopping takes).
#include "kestrel/cli/supervisor.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using kestrel::cli::LaunchFile;
using kestrel::cli::ProcessSpec;
using kestrel::cli::supervise;
using kestrel::cli::SupervisorOptions;

namespace {

ProcessSpec sh(const std::string& name, const std::string& script, bool required = true, bool exit_with = false) {
  ProcessSpec p;
  p.name = name;
  p.command = {"/bin/sh", "-c", script};
  p.required = required;
  p.exit_with = exit_with;
  return p;
}

struct Run {
  int code;
  std::vector<std::pair<std::string, std::string>> lines;  // (process, line) in the order printed
  std::string supervisor_log;                              // what the supervisor itself said (stderr)

  // Index of the first line `line` of `process`, or -1.
  int index(const std::string& process, const std::string& line) const {
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i].first == process && lines[i].second == line) return static_cast<int>(i);
    return -1;
  }
  std::string first_line(const std::string& process) const {
    for (const auto& [p, l] : lines)
      if (p == process) return l;
    return "";
  }
};

Run run(std::vector<ProcessSpec> processes, double stop_timeout_s = 5.0,
        std::function<void(const std::string&, const std::string&)> also = {}) {
  LaunchFile f;
  f.path = "test";
  f.processes = std::move(processes);
  Run r;
  SupervisorOptions o;
  o.stop_timeout_s = stop_timeout_s;
  o.on_line = [&r, also](const std::string& p, const std::string& l) {
    r.lines.emplace_back(p, l);
    if (also) also(p, l);
  };
  testing::internal::CaptureStderr();
  r.code = supervise(f, o);
  r.supervisor_log = testing::internal::GetCapturedStderr();
  return r;
}

// A directory of its own for the children's signal files, removed afterwards.
struct Dir {
  Dir() : path(std::filesystem::temp_directory_path() / ("kestrel_supervisor_test_" + std::to_string(getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~Dir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::filesystem::path path;
};

// Shell: wait until FILE exists (polled; the test's own timeout bounds a broken run).
std::string until_exists(const std::string& file) { return "while [ ! -e " + file + " ]; do sleep 0.01; done; "; }

}  // namespace

TEST(Supervisor, ExitWithProcessDecidesTheCodeAndStopsTheRest) {
  Dir d;
  auto r = run({sh("server", "trap 'echo bye; exit 0' INT; touch " + d.file("ready") + "; while true; do sleep 0.05; done", true),
                sh("client", until_exists(d.file("ready")) + "echo done; exit 7", true, true)});
  EXPECT_EQ(r.code, 7);
  EXPECT_EQ(r.first_line("client"), "done");
  EXPECT_EQ(r.first_line("server"), "bye");  // it got SIGINT and could clean up
  // ... because the client ended: its last word came first.
  EXPECT_GE(r.index("client", "done"), 0);
  EXPECT_LT(r.index("client", "done"), r.index("server", "bye"));
  EXPECT_EQ(r.supervisor_log.find("killing it"), std::string::npos) << r.supervisor_log;
}

TEST(Supervisor, RequiredProcessDyingStopsAllWithNonZeroExit) {
  Dir d;
  auto r = run({sh("steady", "trap 'echo stopped; exit 0' INT; touch " + d.file("ready") + "; while true; do sleep 0.05; done"),
                sh("crasher", until_exists(d.file("ready")) + "exit 3")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.supervisor_log.find("required process 'crasher'"), std::string::npos) << r.supervisor_log;
  EXPECT_EQ(r.first_line("steady"), "stopped");  // the one still running was told to stop
}

TEST(Supervisor, NonRequiredExitDoesNotStopOthers) {
  // main finishes only once the supervisor has reaped helper (until then helper's pid exists,
  // as a zombie): helper's exit was handled while main ran, and main was left to finish.
  Dir d;
  auto r = run({sh("helper", "echo $$ > " + d.file("helper.pid") + ".tmp; mv " + d.file("helper.pid") + ".tmp " +
                                 d.file("helper.pid") + "; exit 4",
                   false),
                sh("main", until_exists(d.file("helper.pid")) + "while kill -0 $(cat " + d.file("helper.pid") +
                               ") 2>/dev/null; do sleep 0.01; done; echo finished; exit 0",
                   true, true)});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.supervisor_log.find("'helper' exited with code 4"), std::string::npos) << r.supervisor_log;
  EXPECT_EQ(r.first_line("main"), "finished");
}

TEST(Supervisor, AllEndingCleanlyGivesZero) {
  auto r = run({sh("a", "echo one; echo two 1>&2"), sh("b", "echo three")});
  EXPECT_EQ(r.code, 0);
  int a = 0;
  for (const auto& [p, l] : r.lines) a += p == "a";
  EXPECT_EQ(a, 2);
}

TEST(Supervisor, AProcessIgnoringSigintIsKilledAfterTheTimeout) {
  Dir d;
  auto r = run({sh("stubborn", "trap '' INT; echo $$; touch " + d.file("ready") + "; while true; do sleep 0.05; done"),
                sh("quit", until_exists(d.file("ready")) + "exit 0", true, true)},
               0.5);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.supervisor_log.find("'stubborn' did not stop within"), std::string::npos) << r.supervisor_log;
  EXPECT_NE(r.supervisor_log.find("killing it"), std::string::npos) << r.supervisor_log;
  // And it is gone: its pid no longer names a process (it was killed and reaped).
  const pid_t pid = static_cast<pid_t>(std::stol(r.first_line("stubborn")));
  ASSERT_GT(pid, 0);
  const int alive = kill(pid, 0), why = errno;
  EXPECT_EQ(alive, -1);
  EXPECT_EQ(why, ESRCH);
}

TEST(Supervisor, SigintStopsEverything) {
  // Block SIGINT before the thread exists so it inherits the mask: the signal then waits for
  // supervise()'s signalfd instead of killing the test.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::atomic<bool> ready{false};
  std::thread killer([&] {
    // SIGINT once the child says it is running with its handler in place.
    for (int i = 0; i < 60000 && !ready; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    kill(getpid(), SIGINT);
  });
  auto r = run({sh("forever", "trap 'echo interrupted; exit 0' INT; echo ready; while true; do sleep 0.05; done")}, 5.0,
               [&](const std::string& p, const std::string& l) {
                 if (p == "forever" && l == "ready") ready = true;
               });
  killer.join();
  EXPECT_TRUE(ready);
  EXPECT_EQ(r.code, 130);
  EXPECT_GE(r.index("forever", "interrupted"), 0);  // the child was stopped with SIGINT
}

// A recorder-like process (stop_last) outlives the others when the launch stops: it still sees
// what they print (here: write) while stopping.
TEST(Supervisor, StopLastProcessGetsSigintOnlyAfterTheOthersEnded) {
  const std::string marker = ::testing::TempDir() + "stop_last_" + std::to_string(getpid());
  std::remove(marker.c_str());
  ProcessSpec last = sh("recorder", "trap 'if [ -e " + marker + " ]; then echo saw-it; fi; exit 0' INT; "
                                    "while true; do sleep 0.02; done", false);
  last.stop_last = true;
  ProcessSpec worker = sh("worker", "trap 'sleep 0.3; touch " + marker + "; exit 0' INT; while true; do sleep 0.02; done");
  auto r = run({last, worker, sh("main", "sleep 0.3; exit 0", true, true)});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.first_line("recorder"), "saw-it");  // the worker had finished (and written) before the recorder was asked to stop
  std::remove(marker.c_str());
}

TEST(Supervisor, ProcessesAfterAReadyWhenWaitForItsLine) {
  const std::string marker = ::testing::TempDir() + "ready_" + std::to_string(getpid());
  std::remove(marker.c_str());
  ProcessSpec slow = sh("slow", "sleep 0.4; touch " + marker + "; echo 'listening now'; while true; do sleep 0.02; done");
  slow.ready_when = "listening";
  // Started only once "listening" was printed, so the marker exists when it looks.
  auto r = run({slow, sh("next", "if [ -e " + marker + " ]; then echo after; else echo before; fi; exit 0", true, true)});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.first_line("next"), "after");
  std::remove(marker.c_str());
}

TEST(Supervisor, AReadyWhenProcessThatEndsFirstStopsTheLaunch) {
  ProcessSpec early = sh("early", "echo nope; exit 0");
  early.ready_when = "listening";
  ProcessSpec never = sh("never", "echo started; exit 0", true, true);
  auto r = run({early, never});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.first_line("never"), "");
}
