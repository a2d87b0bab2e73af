#include "map_process.hpp"

#include <signal.h>
#include <time.h>

#include <chrono>
#include <cmath>

#include <spdlog/spdlog.h>

#include "kestrel/common/clock.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/topics.hpp"
#include "map_messages.hpp"

namespace kestrel::mapping {
namespace {

class Stopwatch {
 public:
  Stopwatch() : t0_(SteadyClock::now()) {}
  double ms() const { return ms_since(t0_); }

 private:
  SteadyClock::time_point t0_;
};

MapServerConfig read_config(const Config& config) { return read_map_server_config(config); }

// Clears a flag when it goes out of scope, exceptions included.
struct ClearOnExit {
  std::atomic<bool>* flag;
  ~ClearOnExit() { flag->store(false); }
};

}  // namespace

void block_save_signal() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

MapProcess::MapProcess(runtime::Node& node, const Config& config)
    : node_(node),
      server_(read_config(config)),
      local_pub_(node, topics::local_map),
      octomap_pub_(std::make_shared<runtime::Publisher<kestrel_msgs::msg::Octomap>>(node, topics::octomap)),
      octomap_pending_(std::make_shared<std::atomic<bool>>(false)) {
  const MapServerConfig& c = server_.config();
  const IoResult prior = server_.load_prior();
  if (!prior.ok) config.fail("persistence.prior_map", prior.message);
  if (!c.prior_map_path.empty()) spdlog::info("{}", prior.message);

  runtime::Health& health = node_.health();
  server_.global().set_scan_observer([&health](const ScanResult& r, double ms) {
    health.record_ms("octree_integrate", ms);
    if (!r.accepted) health.count("octree_scans_refused");
  });

  node_.every(std::chrono::duration<double>(1.0 / c.local_rate_hz), [this] { publish_local(); });
  if (c.octomap_rate_hz > 0.0) {
    node_.every(std::chrono::duration<double>(1.0 / c.octomap_rate_hz), [this] { publish_octomap(); });
  }
  node_.every(std::chrono::seconds(1), [this] { update_counters(); });

  signal_thread_ = std::thread([this] { signal_loop(); });

  scan_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::Scan>>(
      node, topics::perception_scan, [this](const kestrel_msgs::msg::Scan& m) { on_scan(m); });
  obstacles_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::ObstacleArray>>(
      node, topics::perception_obstacles, [this](const kestrel_msgs::msg::ObstacleArray& m) { on_obstacles(m); });
  odometry_sub_ = std::make_unique<runtime::Subscriber<nav_msgs::msg::Odometry>>(
      node, topics::odometry, [this](const nav_msgs::msg::Odometry& m) { on_odometry(m); });
  command_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::MapCommand>>(
      node, topics::map_command, [this](const kestrel_msgs::msg::MapCommand& m) { on_command(m); });

  const LocalGrid g = server_.local_grid();
  spdlog::info("local grid {}x{}x{} at {} m, inflation {} m; map/local at {} Hz, map/octomap at {} Hz; saves to '{}'",
               g.size().x(), g.size().y(), g.size().z(), g.resolution(), g.inflation(), c.local_rate_hz,
               c.octomap_rate_hz, c.save_path);
}

MapProcess::~MapProcess() {
  stop_ = true;
  if (signal_thread_.joinable()) signal_thread_.join();
  scan_sub_.reset();
  obstacles_sub_.reset();
  odometry_sub_.reset();
  command_sub_.reset();
  const IoResult r = server_.shutdown();
  if (r.ok) {
    spdlog::info("at exit: {}", r.message);
  } else {
    spdlog::error("at exit: {}", r.message);
  }
}

void MapProcess::signal_loop() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGUSR1);
  const timespec timeout{0, 200'000'000};  // look at stop_ five times a second
  while (!stop_) {
    if (sigtimedwait(&set, nullptr, &timeout) == SIGUSR1) {
      node_.post([this] { save("", "SIGUSR1"); });
    }
  }
}

void MapProcess::error(const std::string& counter, const std::string& message) {
  // Runs on the loop and on the OctoMap worker: Health is thread safe.
  node_.health().data_error(counter, message, steady_s());
}

void MapProcess::on_scan(const kestrel_msgs::msg::Scan& msg) {
  auto scan = std::make_shared<Scan>();
  const std::string why = msgs::from_msg(msg, scan.get());
  if (!why.empty()) {
    error("scans_malformed", why);
    return;
  }
  if (steady_s() - last_odometry_steady_s_ > server_.config().odometry_timeout_s) {
    server_.on_odometry(scan->sensor_origin_m);  // no odometry: centre on the camera
  }
  const double stamp = scan->stamp_s;
  Stopwatch w;
  const ScanResult r = server_.on_scan(std::move(scan));
  node_.health().record_ms("integrate", w.ms());
  if (!r.accepted) {
    error("", r.refusal);
    return;
  }
  if (r.invalid > 0) {
    error("scans_with_invalid_points", "scan " + std::to_string(msg.frame_index()) + ": " +
                                           std::to_string(r.invalid) + " NaN, infinite or zero-length points skipped");
  }
  last_stamp_s_ = stamp;
}

void MapProcess::on_obstacles(const kestrel_msgs::msg::ObstacleArray& msg) {
  auto list = std::make_shared<ObstacleList>();
  const std::string why = msgs::from_msg(msg, list.get());
  if (!why.empty()) {
    error("obstacle_lists_malformed", why);
    return;
  }
  Stopwatch w;
  const std::optional<RefreeResult> r = server_.on_obstacles(std::move(list));
  if (!r) return;  // waits for the scan of its frame
  node_.health().record_ms("refree", w.ms());
  if (r->invalid_skipped > 0) {
    node_.health().count("obstacle_parts_invalid", r->invalid_skipped);
    error("", "obstacles " + std::to_string(msg.frame_index()) + ": " + std::to_string(r->invalid_skipped) +
                  " non-finite or oversized shapes skipped");
  }
}

void MapProcess::on_odometry(const nav_msgs::msg::Odometry& msg) {
  const Eigen::Vector3d p = runtime::from_msg(msg.pose().pose().position());
  if (!p.allFinite()) {
    node_.health().count("odometry_invalid");
    return;
  }
  last_odometry_steady_s_ = steady_s();
  server_.on_odometry(p);
}

void MapProcess::on_command(const kestrel_msgs::msg::MapCommand& msg) {
  namespace C = kestrel_msgs::msg::MapCommand_Constants;
  if (msg.command() == C::SAVE) {
    save(msg.path(), "map/command SAVE");
  } else if (msg.command() == C::CLEAR) {
    server_.clear();
    node_.health().count("clears");
    spdlog::info("map/command CLEAR: both maps emptied, prior forgotten");
  } else {
    error("commands_unknown", "map/command: unknown command " + std::to_string(msg.command()));
  }
}

void MapProcess::save(const std::string& path, const std::string& why) {
  runtime::Health& health = node_.health();
  const std::string target = path.empty() ? server_.config().save_path : path;
  spdlog::info("{}: saving the map to '{}'", why, target);
  server_.save_async(path, [this, &health, why](const IoResult& r) {  // on the OctoMap worker
    if (r.ok) {
      health.count("saves");
      spdlog::info("{}: {}", why, r.message);
    } else {
      error("save_errors", why + ": " + r.message);
    }
  });
}

void MapProcess::publish_local() {
  Stopwatch w;
  const LocalGrid grid = server_.local_grid();
  msgs::to_msg(grid, last_stamp_s_ > 0.0 ? last_stamp_s_ : runtime::now_s(), &local_msg_);
  local_pub_.publish(local_msg_);
  node_.health().record_ms("export", w.ms());
}

void MapProcess::publish_octomap() {
  if (octomap_pending_->exchange(true)) {
    node_.health().count("octomap_skipped");  // the previous snapshot is still being made
    return;
  }
  runtime::Health& health = node_.health();
  const double stamp = last_stamp_s_ > 0.0 ? last_stamp_s_ : runtime::now_s();
  server_.global().run([pub = octomap_pub_, pending = octomap_pending_, &health, stamp](GlobalMap& m) {
    ClearOnExit clear{pending.get()};
    try {
      Stopwatch w;
      kestrel_msgs::msg::Octomap msg;
      msgs::to_msg(m.snapshot(), stamp, &msg);
      pub->publish(msg);
      health.record_ms("octomap_export", w.ms());
    } catch (const std::exception& e) {
      health.count("errors");
      health.report_error(std::string("map/octomap snapshot failed: ") + e.what());
    }
    return 0;
  });
}

void MapProcess::update_counters() {
  runtime::Health& h = node_.health();
  h.clear_data_error_if_quiet(steady_s());  // Running again after 10 s without errors
  const MapServerCounters c = server_.counters();
  h.set_counter("scans", c.scans);
  h.set_counter("scans_refused", c.scans_refused);
  h.set_counter("points_invalid", c.points_invalid);
  h.set_counter("obstacle_lists", c.obstacle_lists);
  h.set_counter("obstacle_lists_superseded", c.obstacle_lists_superseded);
  h.set_counter("refree_obstacles", c.refree_obstacles);
  h.set_counter("recenters", c.recenters);
  const AsyncGlobalMapStats g = server_.global().stats();
  h.set_counter("octree_scans", g.scans_integrated);
  h.set_counter("octree_scans_dropped", g.scans_dropped);
  h.set_counter("octree_job_errors", g.job_errors);
  h.set_counter("octree_queue", g.queued);
}

}  // namespace kestrel::mapping
