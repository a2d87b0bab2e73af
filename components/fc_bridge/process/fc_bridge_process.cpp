#include "fc_bridge_process.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>

#include "kestrel/runtime/topics.hpp"
#include "kestrel/trajectory/trajectory_msg.hpp"
#include "messages.hpp"

namespace kestrel::fc::process {

namespace topics = kestrel::topics;

FcBridgeProcess::FcBridgeProcess(runtime::Node& node, const Config& config)
    : node_(node),
      params_(load_parameters(config)),
      odometry_pub_(node, topics::odometry),
      setpoint_pub_(node, topics::vehicle_setpoint),
      status_pub_(node, topics::vehicle_status),
      ack_pub_(node, topics::vehicle_command_ack) {
  try {
    link_ = open_link(params_.link);
  } catch (const std::exception& e) {
    // A serial device that is not there yet (FC still booting) is retried; a UDP port that cannot
    // be bound is a start-up error.
    if (params_.link.kind == LinkKind::Udp) throw runtime::StartupError(e.what());
    spdlog::warn("{} (retrying every {} s)", e.what(), params_.link.reopen_interval_s);
  }
  bridge_ = std::make_unique<Bridge>(params_.bridge, outputs(), system_time_s());
  spdlog::info("{} over {}, setpoints at {} Hz", to_string(params_.bridge.fc.autopilot),
               link_ ? link_->description() : params_.link.serial.device, params_.loop.rate_hz);

  runtime::SubscriberOptions immediate;
  immediate.delivery = runtime::Delivery::Immediate;
  trajectory_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::BsplineTrajectory>>(
      node, topics::planner_trajectory,
      runtime::Subscriber<kestrel_msgs::msg::BsplineTrajectory>::Callback(
          [this](const kestrel_msgs::msg::BsplineTrajectory& m, const runtime::SampleMeta& meta) {
            {
              std::lock_guard<std::mutex> lock(latency_mutex_);
              waiting_trajectory_id_ = m.trajectory_id();
              waiting_since_ns_ = meta.reception_stamp_ns > 0 ? meta.reception_stamp_ns : runtime::now_ns();
              waiting_ = true;
            }
            bridge_->on_trajectory(trajectory::from_msg(m), system_time_s());
          }),
      immediate);
  command_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::VehicleCommand>>(
      node, topics::vehicle_command,
      [this](const kestrel_msgs::msg::VehicleCommand& m) { bridge_->on_command(from_msg(m), system_time_s()); });
  health_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::Health>>(
      node, topics::health, [this](const kestrel_msgs::msg::Health& m) {
        bridge_->on_health(m.component_name(), m.state(), system_time_s());
      });

  node.every(std::chrono::duration<double>(params_.status_period_s), [this] { publish_status(); });

  receive_thread_ = std::thread([this] { receive_loop(); });
  auto last_woke = std::make_shared<std::int64_t>(0);
  loop_ = std::make_unique<PeriodicLoop>(params_.loop.rate_hz, params_.loop.realtime_priority,
                                         [this, last_woke](const LoopTiming& t) {
                                           bridge_->tick(system_time_s());
                                           auto& h = node_.health();
                                           h.record_ms("setpoint_wake_late", 1e-6 * (t.woke_ns - t.deadline_ns));
                                           if (*last_woke != 0) h.record_ms("setpoint_period", 1e-6 * (t.woke_ns - *last_woke));
                                           *last_woke = t.woke_ns;
                                           h.record_ms("setpoint_tick", 1e-6 * (monotonic_ns() - t.woke_ns));
                                         });
  loop_->start();
  // The thread sets its scheduling first thing; report a refused SCHED_FIFO once.
  for (int i = 0; i < 100 && params_.loop.realtime_priority > 0 && loop_->ticks() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (!loop_->scheduling_error().empty())
    spdlog::warn("setpoint thread runs with normal scheduling: {}", loop_->scheduling_error());
  node.health().set_state(runtime::HealthState::Running);
}

FcBridgeProcess::~FcBridgeProcess() {
  running_ = false;
  loop_.reset();
  if (receive_thread_.joinable()) receive_thread_.join();
  trajectory_sub_.reset();
  command_sub_.reset();
  health_sub_.reset();
}

BridgeOutputs FcBridgeProcess::outputs() {
  BridgeOutputs o;
  o.send = [this](const std::uint8_t* data, std::size_t size) {
    std::shared_ptr<mavlink::Link> link;
    {
      std::lock_guard<std::mutex> lock(link_mutex_);
      link = link_;
    }
    return link && link->send(data, size);
  };
  o.odometry = [this](const VehicleOdometry& odom) { odometry_pub_.publish(to_msg(odom)); };
  o.setpoint = [this](const Setpoint& s) {
    setpoint_pub_.publish(to_msg(s));
    on_setpoint_sent(s);
  };
  o.command_reply = [this](const CommandReply& r) { ack_pub_.publish(to_msg(r, system_time_s())); };
  o.status_changed = [this](const BridgeStatus& s) { status_pub_.publish(to_msg(s, system_time_s())); };
  o.log = [this](LogLevel level, const std::string& message) {
    switch (level) {
      case LogLevel::Debug: spdlog::debug("{}", message); break;
      case LogLevel::Info: spdlog::info("{}", message); break;
      // Problems become the health's last_error (state degraded), which logs them once.
      case LogLevel::Warning:
      case LogLevel::Error: node_.health().report_error(message); break;
    }
  };
  o.count = [this](const char* name, std::uint64_t n) { node_.health().count(name, n); };
  return o;
}

void FcBridgeProcess::on_setpoint_sent(const Setpoint& s) {
  if (s.source != SetpointSource::Trajectory) return;
  std::lock_guard<std::mutex> lock(latency_mutex_);
  if (!waiting_ || s.trajectory_id != waiting_trajectory_id_) return;
  waiting_ = false;
  node_.health().record_ms("trajectory_to_first_setpoint", 1e-6 * static_cast<double>(runtime::now_ns() - waiting_since_ns_));
}

void FcBridgeProcess::publish_status() {
  const double now = system_time_s();
  const BridgeStatus s = bridge_->status(now);
  status_pub_.publish(to_msg(s, now));
  const auto parser = bridge_->parser_counters();
  auto& h = node_.health();
  // Cumulative parser counters as health counters (deltas since the last report).
  static thread_local mavlink::ParserCounters last;
  h.count("mavlink_frames_ok", parser.frames_ok - last.frames_ok);
  h.count("mavlink_bad_crc", parser.bad_crc - last.bad_crc);
  h.count("mavlink_bytes_dropped", parser.bytes_dropped - last.bytes_dropped);
  h.count("mavlink_frames_lost", parser.frames_lost - last.frames_lost);
  h.count("mavlink_unknown_messages", parser.unknown_message - last.unknown_message);
  last = parser;
  if (s.failsafe == Failsafe::None && s.link_up && h.state() == runtime::HealthState::Degraded) h.clear_error();
}

void FcBridgeProcess::receive_loop() {
  std::vector<std::uint8_t> buffer(65536);
  const bool udp = params_.link.kind == LinkKind::Udp;
  int failed_receives = 0;
  std::uint64_t errors_seen = 0;
  while (running_) {
    std::shared_ptr<mavlink::Link> link;
    {
      std::lock_guard<std::mutex> lock(link_mutex_);
      link = link_;
    }
    if (!link) {  // serial device gone: reopen it now and then
      for (double waited = 0.0; running_ && waited < params_.link.reopen_interval_s; waited += 0.05)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (!running_) break;
      try {
        auto fresh = open_link(params_.link);
        spdlog::info("reopened {}", fresh->description());
        node_.health().count("serial_reopened");
        std::lock_guard<std::mutex> lock(link_mutex_);
        link_ = std::move(fresh);
        errors_seen = 0;
        failed_receives = 0;
      } catch (const std::exception& e) {
        spdlog::debug("{}", e.what());
      }
      continue;
    }
    const std::size_t n = link->receive(buffer.data(), buffer.size(), 0.05);
    if (n > 0) {
      bridge_->on_mavlink_bytes(buffer.data(), n, udp, system_time_s());
      failed_receives = 0;
      continue;
    }
    if (udp) continue;
    const std::uint64_t errors = link->counters().receive_errors;
    failed_receives = errors > errors_seen ? failed_receives + 1 : 0;
    errors_seen = errors;
    if (failed_receives >= 3) {  // hung up / unplugged: close it and reopen later
      spdlog::warn("{}: receive errors, closing it to reopen", link->description());
      node_.health().count("serial_lost");
      std::lock_guard<std::mutex> lock(link_mutex_);
      link_.reset();
    }
  }
}

}  // namespace kestrel::fc::process
