#include "kestrel/mission/component_watch.hpp"

#include <cstdio>
#include <stdexcept>

namespace kestrel::mission {

ComponentWatch::ComponentWatch(std::vector<std::string> required, double timeout_s)
    : required_(std::move(required)), timeout_s_(timeout_s) {
  if (!(timeout_s_ > 0.0)) throw std::invalid_argument("ComponentWatch: timeout_s must be positive");
}

void ComponentWatch::on_health(const std::string& component, ComponentState state, const std::string& last_error,
                               double now_s) {
  seen_[component] = Seen{state, last_error, now_s};
}

std::string ComponentWatch::missing(double now_s) const {
  std::string missing;
  for (const auto& name : required_) {
    const auto it = seen_.find(name);
    // Say which way it is missing: a rare abort is only diagnosable from this line.
    std::string why;
    if (it == seen_.end()) {
      why = "no health yet";
    } else if (now_s - it->second.received_s >= timeout_s_) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "silent on system/health for %.1f s", now_s - it->second.received_s);
      why = buf;
    } else if (it->second.state == ComponentState::kStopping) {
      why = "stopping";
    } else if (it->second.state == ComponentState::kError) {
      why = "in error: " + it->second.last_error;
    }
    if (!why.empty()) missing += (missing.empty() ? "" : ", ") + name + " (" + why + ")";
  }
  return missing;
}

}  // namespace kestrel::mission
