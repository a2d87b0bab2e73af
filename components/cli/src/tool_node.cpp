#include <signal.h>

#include <atomic>
#include <stdexcept>

#include "commands.hpp"
#include "kestrel/common/paths.hpp"
#include "kestrel/runtime/component.hpp"
#include "tool_signals.hpp"

namespace kestrel::cli {

namespace {
std::atomic<bool> g_interrupted{false};
void on_signal(int) { g_interrupted = true; }
}  // namespace

void install_interrupt_handler() {
  struct sigaction sa{};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() { return g_interrupted.load(); }

kestrel::runtime::NodeOptions tool_node_options(const DdsFlags& flags, bool track_discovery) {
  kestrel::runtime::NodeOptions o;
  o.component = "cli";
  o.vehicle = flags.vehicle;
  o.dds_profile = flags.profile;
  o.config_dir = kestrel::find_config_dir();
  o.publish_health = false;
  o.exclusive = false;
  o.track_discovery = track_discovery;
  std::size_t used = 0;
  int domain = -1;
  try {
    domain = std::stoi(flags.domain, &used);
  } catch (const std::exception&) {
  }
  if (used != flags.domain.size() || domain < 0 || domain > 232) {
    throw kestrel::runtime::StartupError("domain id '" + flags.domain + "' is not an integer in [0, 232]");
  }
  o.domain_id = domain;
  return o;
}

}  // namespace kestrel::cli
