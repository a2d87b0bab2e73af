// Test fixture: a MAVLink client (what fc_bridge, MAVSDK or QGroundControl would be) talking
// to the simulated flight controller in-process, through the kestrel_mavlink codec only: every
// message crosses as bytes, both ways, one datagram per frame.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "kestrel/sim/fc_endpoint.hpp"
#include "kestrel/sim/fc_endpoint_frames.hpp"
#include "kestrel/sim/vehicle_autopilot.hpp"

namespace kestrel::sim::test {

namespace mav = kestrel::mavlink;

class MavlinkClient {
 public:
  static constexpr double kDt = 0.002;  // the simulator's 500 Hz step

  explicit MavlinkClient(const VehicleParams& params = {}, const Eigen::Vector3d& spawn = Eigen::Vector3d::Zero())
      : autopilot(params, spawn, 0.0), endpoint(autopilot, params.endpoint) {}

  // One message as one datagram to the vehicle; its replies come back through the parser.
  template <class M>
  void send(const M& message) {
    const mav::EncodedFrame f = sender.encode(message);
    send_bytes(f.data(), f.size);
  }
  void send_bytes(const std::uint8_t* data, std::size_t size) {
    std::vector<mav::EncodedFrame> replies;
    endpoint.handle_datagram(data, size, replies);
    receive(replies);
  }

  // COMMAND_LONG to system 1 / component 1; returns the matching COMMAND_ACK's result.
  std::optional<std::uint8_t> command(std::uint16_t cmd, float p1 = 0, float p2 = 0, float p3 = 0, float p4 = 0,
                                      float p5 = 0, float p6 = 0, float p7 = 0, std::uint8_t target_system = 1) {
    mav::CommandLong c;
    c.command = cmd;
    c.param1 = p1, c.param2 = p2, c.param3 = p3, c.param4 = p4, c.param5 = p5, c.param6 = p6, c.param7 = p7;
    c.target_system = target_system;
    c.target_component = 1;
    const std::size_t before = acks.size();
    send(c);
    for (std::size_t i = before; i < acks.size(); ++i) {
      if (acks[i].command == cmd) return acks[i].result;
    }
    return std::nullopt;
  }
  std::optional<std::uint8_t> set_mode(std::uint8_t main_mode, std::uint8_t sub_mode = 0) {
    return command(mav::mav_cmd::kDoSetMode, mav::mav_mode_flag::kCustomModeEnabled, main_mode, sub_mode);
  }

  // Steps the simulation; `each` runs before every step (to stream setpoints at its times).
  void run(double seconds, const std::function<void()>& each = {}) {
    const int steps = static_cast<int>(std::lround(seconds / kDt));
    for (int i = 0; i < steps; ++i) {
      if (each) each();
      autopilot.step(kDt);
      std::vector<mav::EncodedFrame> out;
      endpoint.poll(out);
      receive(out);
    }
  }
  // Runs until `done` holds (checked after each step) or `timeout_s` passes; true if it held.
  bool run_until(const std::function<bool()>& done, double timeout_s, const std::function<void()>& each = {}) {
    const int steps = static_cast<int>(std::lround(timeout_s / kDt));
    for (int i = 0; i < steps; ++i) {
      run(kDt, each);
      if (done()) return true;
    }
    return false;
  }

  // The last ODOMETRY, converted back to Kestrel's frames.
  Eigen::Vector3d position_enu() const {
    return frames::enu_from_ned(Eigen::Vector3d(odometry->x, odometry->y, odometry->z)) + endpoint.local_origin_enu_m();
  }
  Eigen::Vector3d velocity_enu() const {
    return frames::enu_from_ned(Eigen::Vector3d(odometry->vx, odometry->vy, odometry->vz));
  }
  Eigen::Quaterniond attitude_enu_flu() const {
    const auto& q = odometry->q;
    return frames::q_enu_flu_from_ned_frd(Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
  }
  std::uint32_t mode() const { return heartbeat->custom_mode; }
  bool armed() const { return (heartbeat->base_mode & mav::mav_mode_flag::kSafetyArmed) != 0; }

  VehicleAutopilot autopilot;
  FcEndpoint endpoint;
  mav::Sender sender{255, mav::mav_component::kOnboardComputer};
  mav::Parser parser;

  std::optional<mav::Heartbeat> heartbeat;
  std::optional<mav::Odometry> odometry;
  std::optional<mav::LocalPositionNed> local_position;
  std::optional<mav::AttitudeQuaternion> attitude;
  std::optional<mav::SysStatus> sys_status;
  std::optional<mav::ExtendedSysState> extended_sys_state;
  std::optional<mav::Timesync> timesync;
  std::vector<mav::CommandAck> acks;
  std::vector<std::string> texts;
  std::map<std::uint32_t, int> received;  // frames by message id
  std::vector<std::uint8_t> landed_states_seen;
  std::vector<std::uint32_t> modes_seen;  // HEARTBEAT custom modes, on change

 private:
  void receive(const std::vector<mav::EncodedFrame>& frames) {
    for (const mav::EncodedFrame& f : frames) {
      parser.push(f.data(), f.size);
      parser.end_of_datagram();
      mav::Frame frame;
      while (parser.next(frame)) dispatch(frame);
    }
  }
  void dispatch(const mav::Frame& f) {
    ++received[f.message_id];
    if (auto m = mav::decode<mav::Heartbeat>(f)) {
      if (modes_seen.empty() || modes_seen.back() != m->custom_mode) modes_seen.push_back(m->custom_mode);
      heartbeat = m;
    }
    if (auto m = mav::decode<mav::Odometry>(f)) odometry = m;
    if (auto m = mav::decode<mav::LocalPositionNed>(f)) local_position = m;
    if (auto m = mav::decode<mav::AttitudeQuaternion>(f)) attitude = m;
    if (auto m = mav::decode<mav::SysStatus>(f)) sys_status = m;
    if (auto m = mav::decode<mav::ExtendedSysState>(f)) {
      if (landed_states_seen.empty() || landed_states_seen.back() != m->landed_state) {
        landed_states_seen.push_back(m->landed_state);
      }
      extended_sys_state = m;
    }
    if (auto m = mav::decode<mav::Timesync>(f)) timesync = m;
    if (auto m = mav::decode<mav::CommandAck>(f)) acks.push_back(*m);
    if (auto m = mav::decode<mav::Statustext>(f)) texts.push_back(m->text_string());
  }
};

// SET_POSITION_TARGET_LOCAL_NED carrying only a position and a yaw (NED).
inline mav::SetPositionTargetLocalNed position_target_ned(float x, float y, float z, float yaw) {
  namespace tm = mav::position_target_typemask;
  mav::SetPositionTargetLocalNed sp;
  sp.target_system = 1;
  sp.target_component = 1;
  sp.coordinate_frame = mav::mav_frame::kLocalNed;
  sp.type_mask = tm::kVxIgnore | tm::kVyIgnore | tm::kVzIgnore | tm::kAxIgnore | tm::kAyIgnore | tm::kAzIgnore |
                 tm::kYawRateIgnore;
  sp.x = x, sp.y = y, sp.z = z, sp.yaw = yaw;
  return sp;
}

}  // namespace kestrel::sim::test
