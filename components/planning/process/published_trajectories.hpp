// Tells whether kestrel-fc-bridge's current setpoint (vehicle/setpoint) samples one of this
// planner's trajectories, from the ids and start times the planner published. The state machine
// plans from its own trajectory while the bridge flies it, and from the commanded state otherwise
// (ReplanFsm, CommandedState::from_planner), so every trajectory joins what is being flown.
//
// The bridge switches to a queued trajectory at the first setpoint tick at or after its start
// time, so for a short while after a replan it still flies the previous one; that counts as ours.
// Still on an older one switch_grace_s after the newest was due means the bridge refused the
// newest (a jump, a check): then the commanded state is the truth. A rule of the bridge's own
// (hold, take-off, brake) commanded after one of ours was due means it is not flying ours (not
// following yet, a failsafe); commanded before any of ours was due it says nothing — the newest
// setpoint can lag a replan on a loaded machine while the bridge has switched since — and the
// planner keeps to its own trajectory. Not thread safe.
#pragma once

#include <cstdint>
#include <deque>

namespace kestrel::planning {

class PublishedTrajectories {
 public:
  explicit PublishedTrajectories(double switch_grace_s = 0.05, std::size_t keep = 64)
      : grace_s_(switch_grace_s), keep_(keep) {}

  void add(uint32_t id, double start_time_s) {
    entries_.push_back({id, start_time_s});
    while (entries_.size() > keep_) entries_.pop_front();
  }

  // from_trajectory: the setpoint's source is a trajectory; stamp_s: when it was commanded.
  bool flies_ours(bool from_trajectory, uint32_t trajectory_id, double stamp_s) const {
    if (entries_.empty()) return false;
    const Entry& newest = entries_.back();
    bool known = false;
    for (const Entry& e : entries_) known = known || e.id == trajectory_id;
    if (from_trajectory && known) return trajectory_id == newest.id || stamp_s < newest.start_time_s + grace_s_;
    return stamp_s < entries_.front().start_time_s + grace_s_;
  }

  bool empty() const { return entries_.empty(); }

 private:
  struct Entry {
    uint32_t id;
    double start_time_s;
  };
  double grace_s_;
  std::size_t keep_;
  std::deque<Entry> entries_;
};

}  // namespace kestrel::planning
