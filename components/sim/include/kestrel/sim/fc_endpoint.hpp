// The simulator's flight-controller endpoint: speaks MAVLink v2 the way PX4 SITL does on its
// offboard link, in front of a VehicleAutopilot (simulator issue, item 5; DESIGN.md §1).
// Transport-agnostic: bytes or frames in, frames out; the process owns the socket
// (kestrel::mavlink::UdpLink: PX4 SITL listens on 14580 and sends to 14540).
//
// Out: HEARTBEAT (MAV_TYPE_QUADROTOR, MAV_AUTOPILOT_PX4, PX4 custom modes) at 1 Hz; ODOMETRY,
//   LOCAL_POSITION_NED and ATTITUDE_QUATERNION at state_rate_hz (100 Hz); SYS_STATUS;
//   EXTENDED_SYS_STATE; COMMAND_ACK; TIMESYNC replies; STATUSTEXT for autopilot events.
// In: COMMAND_LONG (arm/disarm incl. force, NAV_TAKEOFF, NAV_LAND, DO_SET_MODE,
//   SET_MESSAGE_INTERVAL), SET_MODE, SET_POSITION_TARGET_LOCAL_NED (MAV_FRAME_LOCAL_NED,
//   type_mask honoured), TIMESYNC, HEARTBEAT. VEHICLE.md has the details and the refusals.
//
// Time is the autopilot's clock (time since boot), so call poll() after each autopilot step.
// NED/FRD exist only here (fc_endpoint_frames.hpp). Bad bytes and frames are counted, never
// thrown. Holds a reference to the autopilot, which must outlive it. Not thread safe.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "kestrel/mavlink/frame.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "kestrel/sim/vehicle_autopilot.hpp"
#include "kestrel/sim/vehicle_params.hpp"

namespace kestrel::sim {

struct FcEndpointCounters {
  mavlink::ParserCounters parser;         // malformed bytes: bytes_dropped, bad_crc, ...
  std::uint64_t frames_handled = 0;       // CRC-valid frames acted on
  std::uint64_t frames_ignored = 0;       // CRC-valid frames of messages the endpoint does not use
  std::uint64_t heartbeats_in = 0;
  std::uint64_t commands_in = 0;          // COMMAND_LONG and SET_MODE
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_refused = 0;     // TEMPORARILY_REJECTED, DENIED or FAILED
  std::uint64_t commands_unsupported = 0;
  std::uint64_t commands_wrong_target = 0;  // answered FAILED, as PX4 does
  std::uint64_t setpoints_in = 0;
  std::uint64_t setpoints_accepted = 0;
  std::uint64_t setpoints_wrong_target = 0;
  std::uint64_t setpoints_unsupported_frame = 0;  // coordinate_frame other than MAV_FRAME_LOCAL_NED
  std::uint64_t setpoints_rejected = 0;   // force bit with acceleration, nothing to track, invalid
  std::uint64_t timesync_requests = 0;
  std::uint64_t frames_out = 0;
};

class FcEndpoint {
 public:
  FcEndpoint(VehicleAutopilot& autopilot, const FcEndpointParams& params);  // throws on bad params

  // One UDP datagram (frames never span datagrams, as from mavlink-router or a MAVLink library).
  void handle_datagram(const std::uint8_t* data, std::size_t size, std::vector<mavlink::EncodedFrame>& replies);
  // Bytes of a byte stream (serial): frames may be split anywhere.
  void handle_bytes(const std::uint8_t* data, std::size_t size, std::vector<mavlink::EncodedFrame>& replies);
  // One decoded frame; replies (COMMAND_ACK, TIMESYNC) are appended.
  void handle_frame(const mavlink::Frame& frame, std::vector<mavlink::EncodedFrame>& replies);
  // The telemetry due at the autopilot's current time, and STATUSTEXTs of its new events.
  void poll(std::vector<mavlink::EncodedFrame>& out);

  FcEndpointCounters counters() const;
  // The local NED frame's origin in the world (ENU): the spawn point or the world origin.
  const Eigen::Vector3d& local_origin_enu_m() const { return origin_m_; }

 private:
  struct Stream {
    std::uint32_t message_id;
    std::int64_t default_interval_us;
    std::int64_t interval_us;  // 0: disabled
    std::uint64_t next_us = 0;
  };
  void drain(std::vector<mavlink::EncodedFrame>& replies);
  void handle_command(const mavlink::Frame& frame, std::vector<mavlink::EncodedFrame>& replies);
  void handle_set_mode(const mavlink::Frame& frame, std::vector<mavlink::EncodedFrame>& replies);
  void handle_setpoint(const mavlink::Frame& frame);
  void handle_timesync(const mavlink::Frame& frame, std::vector<mavlink::EncodedFrame>& replies);
  std::uint8_t do_set_mode(float base_mode, float main_mode, float sub_mode);
  std::uint8_t set_message_interval(float message_id, float interval_us);
  std::uint8_t count_result(std::uint8_t mav_result);
  void emit(Stream& stream, std::vector<mavlink::EncodedFrame>& out);
  void out_frame(const mavlink::EncodedFrame& f, std::vector<mavlink::EncodedFrame>& out);

  VehicleAutopilot& autopilot_;
  FcEndpointParams params_;
  Eigen::Vector3d origin_m_;
  mavlink::Parser parser_;
  mavlink::Sender sender_;
  std::vector<Stream> streams_;
  FcEndpointCounters counters_;
};

}  // namespace kestrel::sim
