// kestrel-map's process (map server issue, item 3): a thin shell around MapServer on DDS.
//   in:  perception/scan, perception/obstacles, vehicle/odometry, map/command
//   out: map/local (publish.local_rate_hz), map/octomap (publish.octomap_rate_hz)
//   SIGUSR1 saves to persistence.save_path; the exit saves too (persistence.save_on_exit).
//
// Threads: every callback and timer runs on the node's loop thread, the only one that touches
// MapServer's local grid. The OctoMap runs on MapServer's worker, which also makes the
// map/octomap snapshot, publishes it and writes saves, so the loop never waits for OctoMap.
// A thread of this process takes SIGUSR1 with sigtimedwait and posts the save to the loop;
// main() blocks SIGUSR1 before any thread starts (as the runtime does SIGINT/SIGTERM), so
// the signal is never delivered asynchronously to a thread that does not expect it.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "kestrel/common/config.hpp"
#include "kestrel/mapping/map_server.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/LocalMap.h"
#include "kestrel_msgs/msg/MapCommand.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/Octomap.h"
#include "kestrel_msgs/msg/Scan.h"
#include "nav_msgs/msg/Odometry.h"

namespace kestrel::mapping {

// Blocks SIGUSR1 in the calling thread (and every thread it starts later). Call first in main().
void block_save_signal();

class MapProcess {
 public:
  // Throws ConfigError for bad parameters and for a prior map that cannot be loaded.
  MapProcess(runtime::Node& node, const Config& config);
  ~MapProcess();  // stops the signal thread, finishes the OctoMap work, saves (save_on_exit)

 private:
  void on_scan(const kestrel_msgs::msg::Scan& msg);
  void on_obstacles(const kestrel_msgs::msg::ObstacleArray& msg);
  void on_odometry(const nav_msgs::msg::Odometry& msg);
  void on_command(const kestrel_msgs::msg::MapCommand& msg);
  void publish_local();
  void publish_octomap();
  void save(const std::string& path, const std::string& why);
  void update_counters();
  void error(const std::string& counter, const std::string& message);
  void signal_loop();

  runtime::Node& node_;
  MapServer server_;
  runtime::Publisher<kestrel_msgs::msg::LocalMap> local_pub_;
  std::shared_ptr<runtime::Publisher<kestrel_msgs::msg::Octomap>> octomap_pub_;  // shared with the worker
  std::shared_ptr<std::atomic<bool>> octomap_pending_;
  double last_odometry_steady_s_ = -1e300;
  double last_stamp_s_ = 0.0;
  kestrel_msgs::msg::LocalMap local_msg_;
  std::atomic<bool> stop_{false};
  std::thread signal_thread_;
  // Last: subscriptions start delivering once everything above exists.
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::Scan>> scan_sub_;
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::ObstacleArray>> obstacles_sub_;
  std::unique_ptr<runtime::Subscriber<nav_msgs::msg::Odometry>> odometry_sub_;
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::MapCommand>> command_sub_;
};

}  // namespace kestrel::mapping
