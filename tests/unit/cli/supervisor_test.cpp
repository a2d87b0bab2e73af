// The supervisor with ordinary shell processes: exit codes, required deaths, prefixes, stopping.
#include "kestrel/cli/supervisor.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <map>
#include <thread>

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
  std::multimap<std::string, std::string> lines;
  double seconds;
};

Run run(std::vector<ProcessSpec> processes, double stop_timeout_s = 5.0) {
  LaunchFile f;
  f.path = "test";
  f.processes = std::move(processes);
  Run r;
  SupervisorOptions o;
  o.stop_timeout_s = stop_timeout_s;
  o.on_line = [&r](const std::string& p, const std::string& l) { r.lines.emplace(p, l); };
  auto t0 = std::chrono::steady_clock::now();
  r.code = supervise(f, o);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

TEST(Supervisor, ExitWithProcessDecidesTheCodeAndStopsTheRest) {
  auto r = run({sh("server", "trap 'echo bye; exit 0' INT; while true; do sleep 0.05; done", true),
                sh("client", "sleep 0.3; echo done; exit 7", true, true)});
  EXPECT_EQ(r.code, 7);
  EXPECT_EQ(r.lines.find("client")->second, "done");
  EXPECT_EQ(r.lines.find("server")->second, "bye");  // it got SIGINT and could clean up
  EXPECT_LT(r.seconds, 4.0);
}

TEST(Supervisor, RequiredProcessDyingStopsAllWithNonZeroExit) {
  auto r = run({sh("steady", "while true; do sleep 0.05; done"), sh("crasher", "sleep 0.2; exit 3")});
  EXPECT_EQ(r.code, 1);
}

TEST(Supervisor, NonRequiredExitDoesNotStopOthers) {
  auto r = run({sh("helper", "exit 4", false), sh("main", "sleep 0.4; echo finished; exit 0", true, true)});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.lines.find("main")->second, "finished");
}

TEST(Supervisor, AllEndingCleanlyGivesZero) {
  auto r = run({sh("a", "echo one; echo two 1>&2"), sh("b", "echo three")});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.lines.count("a"), 2u);
}

TEST(Supervisor, AProcessIgnoringSigintIsKilledAfterTheTimeout) {
  auto r = run({sh("stubborn", "trap '' INT; while true; do sleep 0.05; done"), sh("quit", "sleep 0.2; exit 0", true, true)},
               0.5);
  EXPECT_EQ(r.code, 0);
  EXPECT_LT(r.seconds, 4.0);
}

TEST(Supervisor, SigintStopsEverything) {
  // Block SIGINT before the thread exists so it inherits the mask: the signal then waits for
  // supervise()'s signalfd instead of killing the test.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread killer([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(getpid(), SIGINT);
  });
  auto r = run({sh("forever", "while true; do sleep 0.05; done")});
  killer.join();
  EXPECT_EQ(r.code, 130);
}
