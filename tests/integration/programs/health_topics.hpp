// Whether a component's system/health counts samples received on each of the given topics: the
// condition that a component's inputs reach it (its subscriptions matched our publishers and
// data arrived), which a publisher's own matched count cannot show.
#pragma once

#include <string>
#include <vector>

#include "kestrel_msgs/msg/Health.h"

namespace kestrel::test {

inline bool receives_all(const kestrel_msgs::msg::Health& h, const std::vector<std::string>& topics) {
  for (const std::string& name : topics) {
    bool counted = false;
    for (const auto& t : h.topics())
      counted = counted || (t.topic() == name && t.direction() == kestrel_msgs::msg::TopicStat_Constants::SUBSCRIBE &&
                            t.count() > 0);
    if (!counted) return false;
  }
  return true;
}

}  // namespace kestrel::test
