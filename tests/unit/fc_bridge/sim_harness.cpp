#include "sim_harness.hpp"

#include <gtest/gtest.h>

#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"

namespace kestrel::fc::test {

BridgeConfig sim_bridge_config() {
  BridgeConfig c;
  c.fc.autopilot = Autopilot::Px4;
  c.ground_link.source = GroundLinkSource::None;
  c.geofence.enabled = true;
  c.geofence.min_m = {-20, -20, -1};
  c.geofence.max_m = {20, 20, 6};
  return c;
}

sim::VehicleParams sim_vehicle_params() {
  sim::VehicleParams p;
  p.controller.hover_thrust = p.quadrotor.hover_thrust();
  return p;
}

SimHarness::SimHarness(BridgeConfig config, double setpoint_rate_hz, const Eigen::Vector3d& spawn_m)
    : params(sim_vehicle_params()),
      autopilot(params, spawn_m, 0.0),
      endpoint(autopilot, params.endpoint),
      tick_period_s_(1.0 / setpoint_rate_hz) {
  BridgeOutputs o;
  o.send = [this](const std::uint8_t* data, std::size_t size) {
    to_fc_.emplace_back(data, data + size);
    return true;
  };
  o.odometry = [this](const VehicleOdometry& v) {
    odometry = v;
    ++odometry_count;
  };
  o.setpoint = [this](const Setpoint& s) { setpoints.push_back(s); };
  o.command_reply = [this](const CommandReply& r) { replies.push_back(r); };
  o.status_changed = [this](const BridgeStatus& s) { statuses.push_back(s); };
  o.log = [this](LogLevel, const std::string& m) { logs.push_back(std::to_string(autopilot.time_s()) + " " + m); };
  bridge = std::make_unique<Bridge>(config, o, now());
  next_tick_s_ = now();
  next_health_s_ = now();
}

std::string SimHarness::log_text() const {
  std::string s;
  for (const auto& l : logs) s += l + "\n";
  return s;
}

void SimHarness::step() {
  autopilot.step(0.002);
  std::vector<mavlink::EncodedFrame> out;
  while (!to_fc_.empty()) {
    std::vector<std::uint8_t> d = std::move(to_fc_.front());
    to_fc_.pop_front();
    if (!link_up) continue;
    if (!fc_answers_commands) {
      mavlink::Parser p;
      p.push(d.data(), d.size());
      p.end_of_datagram();
      mavlink::Frame f;
      if (p.next(f) && f.message_id == mavlink::CommandLong::kMessageId) continue;
    }
    endpoint.handle_datagram(d.data(), d.size(), out);
  }
  endpoint.poll(out);
  for (const auto& f : out) {
    if (!link_up) continue;
    std::vector<std::uint8_t> bytes(f.data(), f.data() + f.size);
    if (mangle_to_bridge) mangle_to_bridge(bytes);
    if (bytes.empty()) continue;
    bridge->on_mavlink_bytes(bytes.data(), bytes.size(), true, now());
  }
  if (now() >= next_health_s_) {
    if (planner_alive) bridge->on_health("planner", 1, now());
    if (ground_alive) bridge->on_health("ground", 1, now());
    next_health_s_ += 1.0;
  }
  if (now() + 1e-9 >= next_tick_s_) {
    bridge->tick(now());
    next_tick_s_ += tick_period_s_;
    if (after_tick) after_tick();
  }
}

void SimHarness::run_for(double seconds) {
  const double end = now() + seconds;
  while (now() < end) step();
}

bool SimHarness::run_until(const std::function<bool()>& pred, double timeout_s) {
  const double end = now() + timeout_s;
  while (!pred() && now() < end) step();
  return pred();
}

std::optional<CommandReply> SimHarness::command(CommandKind kind, float altitude_m, double timeout_s) {
  const std::uint32_t id = next_request_id_++;
  const std::size_t before = replies.size();
  bridge->on_command(CommandRequest{id, static_cast<std::uint8_t>(kind), altitude_m}, now());
  auto find = [&]() -> const CommandReply* {
    for (std::size_t i = before; i < replies.size(); ++i)
      if (replies[i].request_id == id) return &replies[i];
    return nullptr;
  };
  run_until([&] { return find() != nullptr; }, timeout_s);
  if (const CommandReply* r = find()) return *r;
  return std::nullopt;
}

bool SimHarness::arm_takeoff_follow(double altitude_m) {
  if (!run_until([&] { return status().link_up && odometry.has_value(); }, 5.0)) {
    ADD_FAILURE() << "no link\n" << log_text();
    return false;
  }
  for (auto [kind, alt] : {std::pair{CommandKind::Arm, 0.0F}, std::pair{CommandKind::Takeoff, static_cast<float>(altitude_m)}}) {
    const auto r = command(kind, alt);
    if (!r || r->result != CommandResult::Accepted) {
      ADD_FAILURE() << command_name(static_cast<std::uint8_t>(kind)) << ": " << (r ? r->message : "no reply") << "\n"
                    << log_text();
      return false;
    }
  }
  if (!run_until([&] { return status().phase == FlightPhase::Airborne; }, 15.0)) {
    ADD_FAILURE() << "take-off did not complete\n" << log_text();
    return false;
  }
  const auto r = command(CommandKind::StartFollowing);
  if (!r || r->result != CommandResult::Accepted) {
    ADD_FAILURE() << "start following: " << (r ? r->message : "no reply") << "\n" << log_text();
    return false;
  }
  return true;
}

}  // namespace kestrel::fc::test
