// A planner/goal as the judges and the goal-latency benchmark send it: a position in `frame`,
// no rotation, stamped `stamp_ns`.
#pragma once

#include <string>

#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel/runtime/convert.hpp"

namespace kestrel::test {

inline geometry_msgs::msg::PoseStamped goal_message(const Eigen::Vector3d& goal, int64_t stamp_ns,
                                                    const std::string& frame = "world") {
  geometry_msgs::msg::PoseStamped m;
  m.header().stamp(runtime::to_time_msg(stamp_ns));
  m.header().frame_id(frame);
  m.pose().position(runtime::to_point(goal));
  m.pose().orientation().w(1.0);
  return m;
}

}  // namespace kestrel::test
