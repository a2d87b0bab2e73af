// "No plan while an input is stale", judged so that it cannot pass on silence: the window is the
// planner/status reports from the first one that gives the stale reason to the newest, and it
// counts only if the planner reported throughout it — enough reports, every one with that reason
// and the same trajectory id (a plan, or a second brake, would have raised it: the id of
// planner/status is the id of the planner's last published trajectory). Shared by
// kestrel-test-planner-poke and kestrel-test-planner-flight.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kestrel_msgs/msg/PlannerStatus.h"

namespace kestrel::test {

struct StaleWindow {
  std::size_t first = 0;       // index of the first report with the reason (== size: none)
  std::size_t reports = 0;     // reports from it to the newest
  std::size_t other_reason = 0;  // of those, reports with another last_failure
  std::size_t other_id = 0;      // ... and with another trajectory id than the first's
  uint32_t trajectory_id = 0;  // the first's trajectory id

  // The planner was seen holding off for at least `min_reports` reports.
  bool observed(std::size_t min_reports) const { return reports >= min_reports && other_reason == 0 && other_id == 0; }
  std::string describe() const {
    return std::to_string(reports) + " planner/status reports from the first stale one, " + std::to_string(other_reason) +
           " with another reason, " + std::to_string(other_id) + " with another trajectory id than " +
           std::to_string(trajectory_id);
  }
};

// The window in `statuses` (in arrival order) starting at or after index `from`.
inline StaleWindow stale_window(const std::vector<kestrel_msgs::msg::PlannerStatus>& statuses, std::size_t from,
                                const std::string& reason) {
  StaleWindow w;
  w.first = statuses.size();
  for (std::size_t i = from; i < statuses.size(); ++i) {
    if (w.first == statuses.size()) {
      if (statuses[i].last_failure() != reason) continue;
      w.first = i;
      w.trajectory_id = statuses[i].trajectory_id();
    }
    ++w.reports;
    w.other_reason += statuses[i].last_failure() != reason;
    w.other_id += statuses[i].trajectory_id() != w.trajectory_id;
  }
  return w;
}

}  // namespace kestrel::test
