// The world of kestrel-test-planner-poke and kestrel-bench-goal-latency, and its feed: a 10 x 10
// x 3 m local map (0.1 m voxels, all observed, origin (-5, -5, 0)) with a wall at x in [2, 2.3],
// |y| < 2, inflated by 0.3 m, and a still vehicle at (0, 0, 1) facing +x that must go around the
// wall to reach anything behind it. WallWorldFeed plays the vehicle and the map server to a
// running kestrel-planner: odometry at 50 Hz (while odometry_on), map/local at 10 Hz, all stamped
// now, and calls `also` on every 50 Hz tick for whatever else its user streams.
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/LocalMap.h"
#include "map_messages.hpp"
#include "nav_msgs/msg/Odometry.h"

namespace kestrel::test {

inline mapping::LocalGrid wall_grid() {
  mapping::LocalGrid g(Eigen::Vector3d(-5, -5, 0), 0.1, Eigen::Vector3i(100, 100, 30), 0.3);
  for (int ix = 0; ix < 100; ++ix)
    for (int iy = 0; iy < 100; ++iy)
      for (int iz = 0; iz < 30; ++iz) {
        const Eigen::Vector3d c = g.center_of(Eigen::Vector3i(ix, iy, iz));
        g.set_unknown(Eigen::Vector3i(ix, iy, iz), false);
        if (c.x() > 2.0 && c.x() < 2.3 && std::abs(c.y()) < 2.0) g.set_occupied(Eigen::Vector3i(ix, iy, iz), true);
      }
  g.update_inflation();
  return g;
}

class WallWorldFeed {
 public:
  using Tick = std::function<void(int tick, double now_s)>;
  explicit WallWorldFeed(runtime::Node& node, Tick also = {})
      : grid_(wall_grid()), odometry_(node, topics::odometry), map_(node, topics::local_map), also_(std::move(also)) {
    mapping::msgs::to_msg(grid_, runtime::now_s(), &map_msg_);
    thread_ = std::thread([this] { run(); });
  }
  ~WallWorldFeed() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  std::atomic<bool> odometry_on{true};
  const mapping::LocalGrid& grid() const { return grid_; }
  // The map/local it sends (a copy to make malformed ones from) and the writers it sends on.
  const kestrel_msgs::msg::LocalMap& map_msg() const { return map_msg_; }
  runtime::Publisher<nav_msgs::msg::Odometry>& odometry() { return odometry_; }
  runtime::Publisher<kestrel_msgs::msg::LocalMap>& map() { return map_; }

 private:
  void run() {
    kestrel_msgs::msg::LocalMap m = map_msg_;
    for (int k = 0; !stop_; ++k) {
      const double now = runtime::now_s();
      if (odometry_on) {
        nav_msgs::msg::Odometry o;
        o.header().frame_id("world");
        o.header().stamp(runtime::to_time_msg(now));
        o.pose().pose().position(runtime::to_point(Eigen::Vector3d(0, 0, 1)));
        o.pose().pose().orientation().w(1.0);
        odometry_.publish(o);
      }
      if (k % 5 == 0) {
        m.header().stamp(runtime::to_time_msg(now));
        map_.publish(m);
      }
      if (also_) also_(k, now);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the streams' own rate
    }
  }

  mapping::LocalGrid grid_;
  kestrel_msgs::msg::LocalMap map_msg_;
  runtime::Publisher<nav_msgs::msg::Odometry> odometry_;
  runtime::Publisher<kestrel_msgs::msg::LocalMap> map_;
  Tick also_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace kestrel::test
