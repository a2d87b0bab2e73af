// Speed of the simulated vehicle, per 500 Hz step: the quadrotor model alone, the autopilot
// (controller + model + battery + flight logic) tracking a moving offboard setpoint, and that
// plus the flight-controller endpoint's telemetry (ODOMETRY, LOCAL_POSITION_NED and
// ATTITUDE_QUATERNION at 100 Hz, heartbeat, status); and one SET_POSITION_TARGET_LOCAL_NED
// datagram handled. JSON on stdout: median and p99 over blocks, the ratio of the endpoint step
// to the autopilot step measured in the same run, and the real-time factor at 500 Hz.
//   kestrel_bench_sim_vehicle [--blocks N]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "block_timing.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/sim/fc_endpoint.hpp"
#include "kestrel/sim/vehicle_autopilot.hpp"

namespace ks = kestrel::sim;
namespace km = kestrel::mavlink;
using kestrel::bench::time_blocks;

namespace {

constexpr double kDt = 0.002;
constexpr int kStepsPerBlock = 5000;  // 10 simulated seconds
volatile double g_sink = 0.0;

ks::TrajectorySetpoint circle(double t) {
  const double r = 2.0, w = 0.75;
  ks::TrajectorySetpoint sp;
  sp.position_m = Eigen::Vector3d(r * std::cos(w * t), r * std::sin(w * t), 2.0);
  sp.velocity_mps = Eigen::Vector3d(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
  sp.acceleration_mps2 = Eigen::Vector3d(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), 0.0);
  sp.yaw_rad = 0.0;
  return sp;
}

// Armed, in OFFBOARD, flying the circle.
ks::VehicleAutopilot flying() {
  ks::VehicleAutopilot ap(ks::VehicleParams{}, Eigen::Vector3d::Zero(), 0.0);
  for (int i = 0; i < 10; ++i) {
    ap.submit_offboard_setpoint(circle(ap.time_s()));
    ap.step(kDt);
  }
  ap.set_mode(ks::FlightMode::kOffboard);
  ap.arm(false);
  for (int i = 0; i < 2500; ++i) {
    if (i % 25 == 0) ap.submit_offboard_setpoint(circle(ap.time_s()));
    ap.step(kDt);
  }
  return ap;
}

// {"median_ns", "p99_ns"} to 1 decimal, and the blocks timed.
kestrel::json::Json result(const kestrel::Percentiles& p) {
  return {{"median_ns", kestrel::json::rounded(p.p50, 1)},
          {"p99_ns", kestrel::json::rounded(p.p99, 1)},
          {"blocks", p.count}};
}

}  // namespace

int main(int argc, char** argv) {
  int blocks = 51;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--blocks") == 0) blocks = std::atoi(argv[i + 1]);
  }

  // The model alone, hovering with a held command.
  ks::Quadrotor quad(ks::QuadrotorParams{}, Eigen::Vector3d(0, 0, 100), 0.0);
  ks::QuadrotorCommand hover;
  hover.thrust = ks::QuadrotorParams{}.hover_thrust();
  hover.thrust_direction_world = Eigen::Vector3d(0.05, 0.02, 1.0).normalized();
  quad.set_command(hover);
  const auto model = time_blocks(blocks, kStepsPerBlock, [&] {
    for (int i = 0; i < kStepsPerBlock; ++i) quad.step(kDt);
    g_sink = g_sink + quad.state().position_m.z();
  });

  // The autopilot flying the circle, with setpoints arriving at 20 Hz.
  ks::VehicleAutopilot ap = flying();
  const auto autopilot = time_blocks(blocks, kStepsPerBlock, [&] {
    for (int i = 0; i < kStepsPerBlock; ++i) {
      if (i % 25 == 0) ap.submit_offboard_setpoint(circle(ap.time_s()));
      ap.step(kDt);
    }
    g_sink = g_sink + ap.quadrotor().state().position_m.x();
  });

  // The same plus the endpoint's telemetry, encoded every step it is due.
  ks::VehicleAutopilot ap2 = flying();
  ks::FcEndpoint endpoint(ap2, ks::FcEndpointParams{});
  std::vector<km::EncodedFrame> out;
  std::size_t bytes = 0;
  const auto with_endpoint = time_blocks(blocks, kStepsPerBlock, [&] {
    for (int i = 0; i < kStepsPerBlock; ++i) {
      if (i % 25 == 0) ap2.submit_offboard_setpoint(circle(ap2.time_s()));
      ap2.step(kDt);
      out.clear();
      endpoint.poll(out);
      for (const auto& f : out) bytes += f.size;
    }
  });

  // One setpoint datagram in (parse, decode, convert, submit).
  km::Sender client(255, km::mav_component::kOnboardComputer);
  km::SetPositionTargetLocalNed sp;
  sp.target_system = 1;
  sp.target_component = 1;
  sp.x = 1.0F, sp.y = 2.0F, sp.z = -2.0F, sp.vx = 0.5F;
  sp.type_mask = km::position_target_typemask::kYawRateIgnore;
  const km::EncodedFrame frame = client.encode(sp);
  std::vector<km::EncodedFrame> replies;
  constexpr int kDatagrams = 10000;
  const auto setpoint_in = time_blocks(blocks, kDatagrams, [&] {
    for (int i = 0; i < kDatagrams; ++i) endpoint.handle_datagram(frame.data(), frame.size, replies);
  });

  using kestrel::json::rounded;
  kestrel::json::Json j;
  j["benchmark"] = "sim_vehicle";
  j["step_dt_s"] = rounded(kDt, 3);
  j["cases"] = {{"quadrotor_step", result(model)},
                {"autopilot_step", result(autopilot)},
                {"autopilot_step_with_endpoint", result(with_endpoint)},
                {"setpoint_datagram_in", result(setpoint_in)}};
  j["endpoint_over_autopilot_ratio"] = rounded(with_endpoint.p50 / autopilot.p50, 3);
  j["real_time_factor_at_500hz"] = std::llround(kDt * 1e9 / with_endpoint.p50);
  j["telemetry_bytes_per_simulated_s"] =
      std::llround(static_cast<double>(bytes) / (static_cast<double>(blocks + 1) * kStepsPerBlock * kDt));
  std::fputs(kestrel::json::to_text(j).c_str(), stdout);
  return g_sink == 12345.678 ? 1 : 0;
}
