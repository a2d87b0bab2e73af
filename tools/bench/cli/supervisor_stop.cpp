// kestrel-bench-supervisor: how long `kestrel launch`'s supervisor takes to run and stop a
// launch (its unit test once asserted wall-clock bounds, < 4 s; it now checks who stopped, how
// and in which order). Two cases, each --runs times, every one against a baseline in the same
// run: the same two shell processes started, stopped and reaped by hand (fork/exec, waitpid,
// kill) with nothing else to do.
//   exit_with   a server that stops on SIGINT and a client (exit_with) that exits once the
//               server is ready: the supervisor then SIGINTs the server and waits for it;
//   kill_after  the server ignores SIGINT: after stop_timeout (--timeout, 0.5 s) it is SIGKILLed.
// Reported: p50 / p99 / max of the whole run (start to all reaped) for both, and their ratio.
// Output: a table on stdout and JSON (--out).
//
//   build/bin/kestrel-bench-supervisor [--runs 20] [--timeout 0.5] [--out build/bench/supervisor.json]
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/cli/supervisor.hpp"
#include "kestrel/common/clock.hpp"
#include "kestrel/common/stats.hpp"

namespace fs = std::filesystem;
using Clock = kestrel::SteadyClock;
using kestrel::ms_since;

namespace {

struct Scripts {
  std::string server, client;
};

// The server makes `ready` once its trap is set; the client waits for it, then exits 7.
Scripts scripts(const std::string& ready, bool server_ignores_sigint) {
  const std::string trap = server_ignores_sigint ? "trap '' INT; " : "trap 'exit 0' INT; ";
  return {trap + "touch " + ready + "; while true; do sleep 0.05; done",
          "while [ ! -e " + ready + " ]; do sleep 0.01; done; exit 7"};
}


double with_supervisor(const Scripts& s, double timeout_s) {
  kestrel::cli::LaunchFile f;
  f.path = "bench";
  kestrel::cli::ProcessSpec server, client;
  server.name = "server";
  server.command = {"/bin/sh", "-c", s.server};
  client.name = "client";
  client.command = {"/bin/sh", "-c", s.client};
  client.exit_with = true;
  f.processes = {server, client};
  kestrel::cli::SupervisorOptions o;
  o.stop_timeout_s = timeout_s;
  const auto t0 = Clock::now();
  kestrel::cli::supervise(f, o);
  return ms_since(t0);
}

pid_t spawn(const std::string& script) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    sigset_t none;  // the parent blocks SIGINT for supervise(); a child must get it
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    execl("/bin/sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

// The same by hand: wait for the client, SIGINT the server's group, SIGKILL it after the timeout.
double by_hand(const Scripts& s, double timeout_s) {
  const auto t0 = Clock::now();
  const pid_t server = spawn(s.server), client = spawn(s.client);
  int status = 0;
  waitpid(client, &status, 0);
  kill(-server, SIGINT);
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (waitpid(server, &status, WNOHANG) == 0) {
    if (Clock::now() >= deadline) {
      kill(-server, SIGKILL);
      waitpid(server, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return ms_since(t0);
}

struct Case {
  std::string name;
  kestrel::Percentiles supervisor, baseline;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run and stop a two-process launch: the supervisor against the same by hand", "kestrel-bench-supervisor"};
  int runs = 20;
  double timeout_s = 0.5;
  std::string out = "build/bench/supervisor.json";
  app.add_option("--runs", runs, "runs per case and method")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--timeout", timeout_s, "stop timeout of the kill_after case, s")->capture_default_str();
  app.add_option("--out", out, "JSON result file")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  // supervise() reads SIGINT/SIGTERM from a signalfd: they must be blocked in this thread.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  const fs::path dir = fs::temp_directory_path() / ("kestrel_bench_supervisor_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // The supervisor echoes its children and says what it does: keep that off the table.
  const int saved_out = dup(STDOUT_FILENO), saved_err = dup(STDERR_FILENO);
  const int null = open("/dev/null", O_WRONLY);
  std::vector<Case> cases;
  for (const bool ignores : {false, true}) {
    Case c;
    c.name = ignores ? "kill_after" : "exit_with";
    std::vector<double> sup, hand;
    for (int i = 0; i < runs; ++i) {
      // Alternate, so that load drifting during the run falls on both alike.
      const std::string ready = (dir / ("ready" + std::to_string(i))).string();
      const Scripts s = scripts(ready, ignores);
      fs::remove(ready);
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
      sup.push_back(with_supervisor(s, timeout_s));
      fs::remove(ready);
      hand.push_back(by_hand(s, timeout_s));
      dup2(saved_out, STDOUT_FILENO);
      dup2(saved_err, STDERR_FILENO);
    }
    c.supervisor = kestrel::summarize(sup);
    c.baseline = kestrel::summarize(hand);
    cases.push_back(c);
  }
  close(null);
  fs::remove_all(dir);

  std::printf("\n| case (%d runs) | supervisor p50 / p99 / max ms | by hand p50 / p99 / max ms | ratio p50 | ratio p99 |\n|---|---|---|---|---|\n",
              runs);
  std::error_code ec;
  fs::create_directories(fs::path(out).parent_path(), ec);
  std::ofstream o(out);
  o << "{\n  \"runs\": " << runs << ", \"stop_timeout_s\": " << timeout_s << ",\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const double r50 = c.baseline.p50 > 0 ? c.supervisor.p50 / c.baseline.p50 : 0, r99 = c.baseline.p99 > 0 ? c.supervisor.p99 / c.baseline.p99 : 0;
    std::printf("| %s | %.1f / %.1f / %.1f | %.1f / %.1f / %.1f | %.2f | %.2f |\n", c.name.c_str(), c.supervisor.p50,
                c.supervisor.p99, c.supervisor.max, c.baseline.p50, c.baseline.p99, c.baseline.max, r50, r99);
    o << "  \"" << c.name << "\": {\"supervisor_p50_ms\": " << c.supervisor.p50 << ", \"supervisor_p99_ms\": " << c.supervisor.p99
      << ", \"supervisor_max_ms\": " << c.supervisor.max << ", \"by_hand_p50_ms\": " << c.baseline.p50
      << ", \"by_hand_p99_ms\": " << c.baseline.p99 << ", \"by_hand_max_ms\": " << c.baseline.max << ", \"ratio_p50\": " << r50
      << ", \"ratio_p99\": " << r99 << "}" << (i + 1 < cases.size() ? "," : "") << "\n";
  }
  o << "}\n";
  std::cerr << "[bench] wrote " << out << "\n";
  return 0;
}
