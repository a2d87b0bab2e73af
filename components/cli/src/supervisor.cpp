#include "kestrel/cli/supervisor.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <thread>
#include <vector>

extern char** environ;

namespace kestrel::cli {

namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  const ProcessSpec* spec = nullptr;
  pid_t pid = -1;
  int out_fd = -1;
  int err_fd = -1;
  std::string out_buf;
  std::string err_buf;
  bool running = false;
  bool ready = false;  // printed its ready_when line
  int status = 0;
};

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

const char* kColors[] = {"\033[36m", "\033[33m", "\033[35m", "\033[32m", "\033[34m", "\033[31m"};

class Runner {
 public:
  Runner(const LaunchFile& file, const SupervisorOptions& options) : file_(file), options_(options) {
    for (std::size_t i = 0; i < file.processes.size(); ++i) {
      if (file.processes[i].name.size() > width_) width_ = file.processes[i].name.size();
    }
  }

  int run() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGCHLD);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    sfd_ = signalfd(-1, &set, SFD_CLOEXEC | SFD_NONBLOCK);

    children_.resize(file_.processes.size());
    int result = -1;
    for (std::size_t i = 0; i < file_.processes.size() && result < 0; ++i) {
      const auto& spec = file_.processes[i];
      if (spec.delay_s > 0) result = pump_for(spec.delay_s);
      if (result >= 0) break;
      if (!spawn(i)) {
        result = 1;
        break;
      }
      if (!spec.ready_when.empty()) result = wait_ready(i);
    }
    while (result < 0) {
      if (none_running()) {
        result = 0;
        break;
      }
      result = pump_for(0.2);
    }
    stop_all();
    close(sfd_);
    return result;
  }

 private:
  bool spawn(std::size_t i) {
    Child& c = children_[i];
    c.spec = &file_.processes[i];
    int out[2], err[2];
    if (pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0) {
      std::cerr << "kestrel launch: cannot create pipes for '" << c.spec->name << "'\n";
      return false;
    }
    std::vector<std::string> env_strings;
    for (char** e = environ; *e != nullptr; ++e) {
      std::string kv = *e;
      auto eq = kv.find('=');
      if (eq != std::string::npos && c.spec->env.count(kv.substr(0, eq))) continue;
      env_strings.push_back(kv);
    }
    for (const auto& kv : c.spec->env) env_strings.push_back(kv.first + "=" + kv.second);
    std::vector<char*> envp, argv;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> args = c.spec->command;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);

    pid_t parent = getpid();
    pid_t pid = fork();
    if (pid < 0) {
      std::cerr << "kestrel launch: fork failed for '" << c.spec->name << "'\n";
      return false;
    }
    if (pid == 0) {
      setpgid(0, 0);
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(1);  // the supervisor died before prctl
      sigset_t none;
      sigemptyset(&none);
      pthread_sigmask(SIG_SETMASK, &none, nullptr);
      dup2(out[1], STDOUT_FILENO);
      dup2(err[1], STDERR_FILENO);
      execve(argv[0], argv.data(), envp.data());
      std::fprintf(stderr, "cannot execute %s: %s\n", argv[0], std::strerror(errno));
      _exit(127);
    }
    setpgid(pid, pid);
    close(out[1]);
    close(err[1]);
    fcntl(out[0], F_SETFL, O_NONBLOCK);
    fcntl(err[0], F_SETFL, O_NONBLOCK);
    c.pid = pid;
    c.out_fd = out[0];
    c.err_fd = err[0];
    c.running = true;
    return true;
  }

  // Pumps until child i printed its ready_when line; an exit code if the launch must end instead.
  int wait_ready(std::size_t i) {
    const ProcessSpec& spec = file_.processes[i];
    const auto deadline = Clock::now() + std::chrono::duration<double>(spec.ready_timeout_s);
    while (!children_[i].ready) {
      if (!children_[i].running) {
        say("'" + spec.name + "' ended before it was ready (it never printed \"" + spec.ready_when + "\")");
        return 1;
      }
      if (Clock::now() >= deadline) {
        say("'" + spec.name + "' did not print \"" + spec.ready_when + "\" within " +
            std::to_string(static_cast<int>(spec.ready_timeout_s)) + " s; stopping");
        return 1;
      }
      const int code = pump_for(0.05);
      if (code >= 0) return code;
    }
    return -1;
  }

  bool none_running() const {
    for (const auto& c : children_)
      if (c.running || c.out_fd >= 0 || c.err_fd >= 0) return false;
    return true;
  }

  // Forwards output and handles signals for up to `seconds`; returns an exit code when the
  // launch must end, -1 otherwise.
  int pump_for(double seconds) {
    auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    while (true) {
      std::vector<pollfd> fds;
      std::vector<std::pair<std::size_t, bool>> owners;
      fds.push_back({sfd_, POLLIN, 0});
      owners.push_back({0, false});
      for (std::size_t i = 0; i < children_.size(); ++i) {
        if (children_[i].out_fd >= 0) {
          fds.push_back({children_[i].out_fd, POLLIN, 0});
          owners.push_back({i, false});
        }
        if (children_[i].err_fd >= 0) {
          fds.push_back({children_[i].err_fd, POLLIN, 0});
          owners.push_back({i, true});
        }
      }
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left < 0) left = 0;
      int n = poll(fds.data(), fds.size(), static_cast<int>(left));
      if (n > 0) {
        for (std::size_t k = 1; k < fds.size(); ++k) {
          if (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) read_from(owners[k].first, owners[k].second);
        }
        if (fds[0].revents & POLLIN) {
          int code = handle_signals();
          if (code >= 0) return code;
        }
      }
      if (Clock::now() >= deadline) return -1;
    }
  }

  // Returns true if it read something (the pipes are non-blocking: a grandchild that keeps
  // one open must not stall the supervisor).
  bool read_from(std::size_t i, bool is_err) {
    Child& c = children_[i];
    int& fd = is_err ? c.err_fd : c.out_fd;
    std::string& buf = is_err ? c.err_buf : c.out_buf;
    char tmp[4096];
    ssize_t r = read(fd, tmp, sizeof(tmp));
    if (r < 0 && (errno == EAGAIN || errno == EINTR)) return false;
    if (r <= 0) {
      if (!buf.empty()) emit(i, is_err, buf);
      buf.clear();
      close(fd);
      fd = -1;
      return false;
    }
    buf.append(tmp, static_cast<std::size_t>(r));
    std::size_t nl;
    while ((nl = buf.find('\n')) != std::string::npos) {
      emit(i, is_err, buf.substr(0, nl));
      buf.erase(0, nl + 1);
    }
    return true;
  }

  void emit(std::size_t i, bool is_err, const std::string& line) {
    const std::string& name = file_.processes[i].name;
    std::string prefix = "[" + name + "]" + std::string(width_ - name.size() + 1, ' ');
    if (options_.color) prefix = std::string(kColors[i % 6]) + prefix + "\033[0m";
    (is_err ? std::cerr : std::cout) << prefix << line << '\n' << std::flush;
    const std::string& ready_when = file_.processes[i].ready_when;
    if (!ready_when.empty() && line.find(ready_when) != std::string::npos) children_[i].ready = true;
    if (options_.on_line) options_.on_line(name, line);
  }

  void say(const std::string& line) { std::cerr << "[launch] " << line << '\n' << std::flush; }

  int handle_signals() {
    signalfd_siginfo info;
    int code = -1;
    while (read(sfd_, &info, sizeof(info)) == sizeof(info)) {
      if (info.ssi_signo == SIGINT || info.ssi_signo == SIGTERM) {
        say(std::string(info.ssi_signo == SIGINT ? "SIGINT" : "SIGTERM") + ": stopping all processes");
        code = 128 + static_cast<int>(info.ssi_signo);
      } else if (info.ssi_signo == SIGCHLD) {
        int c = reap();
        if (code < 0) code = c;
      }
    }
    return code;
  }

  // Collects exited children; returns an exit code if the launch must end.
  int reap() {
    int code = -1;
    while (true) {
      int status = 0;
      pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid <= 0) break;
      for (auto& c : children_) {
        if (c.pid != pid || !c.running) continue;
        c.running = false;
        c.status = status;
        drain(c);
        if (stopping_) break;
        if (c.spec->exit_with) {
          say("'" + c.spec->name + "' " + describe_status(status) + "; stopping the others");
          if (code < 0) code = exit_code_of(status);
        } else if (c.spec->required && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
          say("required process '" + c.spec->name + "' (pid " + std::to_string(pid) + ") " + describe_status(status) +
              "; stopping all");
          if (code < 0) code = 1;
        } else {
          say("'" + c.spec->name + "' " + describe_status(status));
        }
      }
    }
    return code;
  }

  void drain(Child& c) {
    std::size_t i = static_cast<std::size_t>(&c - children_.data());
    while (c.out_fd >= 0 && read_from(i, false)) {
    }
    while (c.err_fd >= 0 && read_from(i, true)) {
    }
  }

  // SIGINT to every process group, those marked stop_last only once the others have ended; what
  // is left after stop_timeout_s (per round) gets SIGKILL.
  void stop_all() {
    stopping_ = true;
    for (const bool last : {false, true}) {
      for (auto& c : children_) {
        if (c.running && c.spec->stop_last == last) kill(-c.pid, SIGINT);
      }
      auto deadline = Clock::now() + std::chrono::duration<double>(options_.stop_timeout_s);
      while (Clock::now() < deadline) {
        bool any = false;
        for (auto& c : children_) any = any || (c.running && c.spec->stop_last == last);
        if (!any) break;
        pump_for(0.05);
        reap();
      }
      for (auto& c : children_) {
        if (!c.running || c.spec->stop_last != last) continue;
        say("'" + c.spec->name + "' did not stop within " + std::to_string(static_cast<int>(options_.stop_timeout_s)) +
            " s; killing it");
        kill(-c.pid, SIGKILL);
        int status = 0;
        waitpid(c.pid, &status, 0);
        c.running = false;
        drain(c);
      }
    }
  }

  const LaunchFile& file_;
  SupervisorOptions options_;
  std::vector<Child> children_;
  std::size_t width_ = 0;
  int sfd_ = -1;
  bool stopping_ = false;
};

}  // namespace

int supervise(const LaunchFile& file, const SupervisorOptions& options) { return Runner(file, options).run(); }

}  // namespace kestrel::cli
