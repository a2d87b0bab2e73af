#include "step_input.hpp"

#include <poll.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include <spdlog/spdlog.h>

namespace kestrel::capture::process {

StepInput::StepInput(std::function<void(int)> on_step, std::function<void()> on_quit)
    : on_step_(std::move(on_step)), on_quit_(std::move(on_quit)), thread_([this] { loop(); }) {}

StepInput::~StepInput() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void StepInput::loop() {
  std::string pending;
  char buf[256];
  while (!stop_) {
    pollfd p{STDIN_FILENO, POLLIN, 0};
    const int r = ::poll(&p, 1, 200);  // look at stop_ five times a second
    if (r <= 0) continue;
    const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
    if (n <= 0) {
      spdlog::info("stepped replay: stdin closed; no further frames will be released");
      return;
    }
    pending.append(buf, static_cast<std::size_t>(n));
    std::size_t nl;
    while ((nl = pending.find('\n')) != std::string::npos) {
      std::string line = pending.substr(0, nl);
      pending.erase(0, nl + 1);
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
      if (line == "q") {
        on_quit_();
        return;
      }
      int frames = 1;
      if (!line.empty()) {
        char* end = nullptr;
        const long v = std::strtol(line.c_str(), &end, 10);
        if (end != line.c_str() + line.size() || v < 1 || v > 1000000) {
          spdlog::warn("stepped replay: '{}' is not a frame count (an empty line steps one frame)", line);
          continue;
        }
        frames = static_cast<int>(v);
      }
      on_step_(frames);
    }
  }
}

}  // namespace kestrel::capture::process
