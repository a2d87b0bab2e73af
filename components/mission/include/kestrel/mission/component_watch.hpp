// Whether the components a flight needs are alive, from their system/health reports: each must
// have reported, within timeout_s, and be neither stopping nor in error. The judge aborts a
// simulated flight when one is lost; a ground station shows it. Explicit time; not thread safe.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace kestrel::mission {

// kestrel_msgs/Health's STATE_* values.
enum class ComponentState : uint8_t { kStarting = 0, kRunning = 1, kDegraded = 2, kError = 3, kStopping = 4 };

class ComponentWatch {
 public:
  ComponentWatch(std::vector<std::string> required, double timeout_s);

  void on_health(const std::string& component, ComponentState state, const std::string& last_error, double now_s);
  // "" when every required component is alive; otherwise each missing one with how it is
  // missing: "map (no health yet), planner (silent on system/health for 3.2 s), sim (stopping),
  // perception (in error: no depth)".
  std::string missing(double now_s) const;
  const std::vector<std::string>& required() const { return required_; }

 private:
  struct Seen {
    ComponentState state = ComponentState::kStarting;
    std::string last_error;
    double received_s = 0.0;
  };
  std::vector<std::string> required_;
  double timeout_s_;
  std::map<std::string, Seen> seen_;
};

}  // namespace kestrel::mission
