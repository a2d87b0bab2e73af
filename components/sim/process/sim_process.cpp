#include "sim_process.hpp"

#include <time.h>

#include <cmath>

#include <spdlog/spdlog.h>

#include "kestrel/sim/truth.hpp"
#include "kestrel/sim/vehicle_params.hpp"

namespace kestrel::sim {

namespace {

int64_t system_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void sleep_until_monotonic(int64_t t_ns) {
  timespec ts{};
  ts.tv_sec = t_ns / 1000000000LL;
  ts.tv_nsec = t_ns % 1000000000LL;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

Eigen::Vector3d spawn_point(const World& w) { return {w.start().x(), w.start().y(), 0.0}; }

double spawn_yaw(const World& w) {
  Eigen::Vector3d d = w.goal() - w.start();
  return std::atan2(d.y(), d.x());
}

}  // namespace

namespace {
// World construction reports a bad scenario as a ConfigError naming the scenario file.
World make_world(const SimProcessParams& p) {
  return load_world(p.scenario, p.seed > 0 ? std::optional<uint32_t>(p.seed) : std::nullopt);
}
}  // namespace

SimProcess::SimProcess(runtime::Node& node, const Config& config, const std::string& scenario_flag,
                       const std::string& seed_flag)
    : node_(node),
      params_(SimProcessParams::from_config(config, scenario_flag, seed_flag)),
      world_(make_world(params_)),
      camera_(world_, DepthCameraConfig::from_config(config.child("camera"))),
      vehicle_params_(load_vehicle_params(config.child("vehicle"))),
      autopilot_(vehicle_params_, spawn_point(world_), spawn_yaw(world_)),
      endpoint_(autopilot_, vehicle_params_.endpoint),
      link_(params_.link),
      depth_pub_(node, topics::depth_image),
      info_pub_(node, topics::depth_camera_info),
      truth_pub_(node, topics::sim_truth),
      obstacles_pub_(node, topics::sim_obstacles),
      start_system_ns_(system_now_ns()) {
  truth_.q_world_body = autopilot_.quadrotor().state().q_world_body;
  truth_.position_m = autopilot_.quadrotor().state().position_m;
  truth_.velocity_mps.setZero();
  truth_.acceleration_mps2.setZero();
  truth_.min_clearance_m = std::numeric_limits<double>::infinity();
  truth_.stamp_ns = start_system_ns_;
  spdlog::info("scenario {} (seed {}): {} static obstacles, {} agents; MAVLink {} ", world_.spec().name, world_.seed(),
               world_.static_obstacles().size(), world_.agent_count(), link_.description());
  physics_thread_ = std::thread([this] { physics_loop(); });
  camera_thread_ = std::thread([this] { camera_loop(); });
  node.every(std::chrono::duration<double>(1.0 / params_.truth_rate_hz), [this] { publish_truth(); });
}

SimProcess::~SimProcess() {
  stop_ = true;
  if (physics_thread_.joinable()) physics_thread_.join();
  if (camera_thread_.joinable()) camera_thread_.join();
}

TruthSample SimProcess::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return truth_;
}

void SimProcess::physics_loop() {
  const double dt = 1.0 / params_.physics_rate_hz;
  const int64_t period_ns = static_cast<int64_t>(std::llround(1e9 * dt));
  const int64_t start_ns = monotonic_ns();
  PhysicsState ps(start_ns, system_now_ns());
  while (!stop_) {
    // Sim time is wall time: after a stall (the machine did not schedule us) the steps that are
    // due run back to back, so time_boot, agents and stamps never fall behind the wall clock.
    const uint64_t due = static_cast<uint64_t>((monotonic_ns() - start_ns) / period_ns);
    if (due > ps.steps + 1) ps.late_steps += due - ps.steps - 1;
    {
      const int64_t before = monotonic_ns(), realtime = system_now_ns();
      if (const int64_t step = ps.stamps.measure(before, realtime, monotonic_ns())) {
        spdlog::warn("system clock stepped by {:+.3f} s against the monotonic clock: stamps follow it ({} step(s))",
                     1e-9 * static_cast<double>(step), ps.stamps.steps());
      }
    }
    while (ps.steps < due && !stop_) {
      physics_step(dt, ps);
      if (ps.steps % static_cast<uint64_t>(params_.physics_rate_hz) == 0) publish_physics_counters(ps);  // once a second
    }
    sleep_until_monotonic(start_ns + static_cast<int64_t>(ps.steps + 1) * period_ns);
  }
}

// One physics step: the MAVLink that arrived, the autopilot, the telemetry due, then the judge.
void SimProcess::physics_step(double dt, PhysicsState& ps) {
  while (std::size_t n = link_.receive(ps.buffer.data(), ps.buffer.size(), 0.0)) {
    endpoint_.handle_datagram(ps.buffer.data(), n, ps.out);
  }
  autopilot_.step(dt);
  endpoint_.poll(ps.out);
  for (const auto& f : ps.out) link_.send(f.data(), f.size);
  ps.out.clear();
  ++ps.steps;
  judge_step(ps);
}

// Judge the step against the true world: the vehicle as a sphere, every agent where it is now;
// the result goes into truth_ for sim/truth and the camera.
void SimProcess::judge_step(PhysicsState& ps) {
  const double t = autopilot_.time_s();
  if (!ps.agents_origin_s && (params_.agents_start == SimProcessParams::AgentsStart::kAtStart ||
                              autopilot_.mode() == FlightMode::kOffboard)) {
    ps.agents_origin_s = t;
    spdlog::info("agents start walking at t={:.2f} s", t);
  }
  const double agents_t = ps.agents_origin_s ? t - *ps.agents_origin_s : 0.0;
  const QuadrotorState& s = autopilot_.quadrotor().state();
  SphereClearance c = sphere_clearance(world_, s.position_m, agents_t, params_.vehicle_radius_m);
  ps.min_clearance = std::min(ps.min_clearance, c.min_m);
  if (c.in_collision && !ps.was_in_collision) {
    ++ps.collisions;
    spdlog::warn("collision at t={:.2f} s at ({:.2f}, {:.2f}, {:.2f}) with {} (clearance {:.3f} m)", t,
                 s.position_m.x(), s.position_m.y(), s.position_m.z(),
                 c.static_m <= c.agents_m ? "static obstacle " + std::to_string(c.static_index)
                                          : "agent " + std::to_string(c.agent_index),
                 c.min_m);
  }
  ps.was_in_collision = c.in_collision;
  std::lock_guard<std::mutex> lock(mutex_);
  truth_.t_s = t;
  truth_.agents_t_s = agents_t;
  truth_.agents_moving = ps.agents_origin_s.has_value();
  truth_.stamp_ns = ps.stamps.stamp_ns(t);
  truth_.position_m = s.position_m;
  truth_.velocity_mps = s.velocity_mps;
  truth_.acceleration_mps2 = s.acceleration_mps2;
  truth_.q_world_body = s.q_world_body;
  truth_.armed = autopilot_.armed();
  truth_.clearance_m = c.min_m;
  truth_.min_clearance_m = ps.min_clearance;
  truth_.in_collision = c.in_collision;
  truth_.collisions = ps.collisions;
  truth_.goal_reached = (s.position_m - world_.goal()).norm() <= params_.goal_tolerance_m;
}

void SimProcess::publish_physics_counters(const PhysicsState& ps) {
  const auto k = endpoint_.counters();
  auto& h = node_.health();
  h.set_counter("mavlink_bytes_dropped", k.parser.bytes_dropped);
  h.set_counter("mavlink_bad_crc", k.parser.bad_crc);
  h.set_counter("mavlink_frames_in", k.parser.frames_ok);
  h.set_counter("mavlink_frames_out", k.frames_out);
  h.set_counter("commands_refused", k.commands_refused);
  h.set_counter("setpoints_accepted", k.setpoints_accepted);
  h.set_counter("physics_late_steps", ps.late_steps);
  h.set_counter("collisions", ps.collisions);
  h.set_counter("realtime_clock_steps", ps.stamps.steps());
}

void SimProcess::camera_loop() {
  const double rate = camera_.config().rate_hz;
  const int64_t period_ns = static_cast<int64_t>(std::llround(1e9 / rate));
  int64_t next_ns = monotonic_ns() + period_ns;
  DepthFrame frame;
  sensor_msgs::msg::Image image;
  kestrel_msgs::msg::ObstacleArray obstacles;
  uint32_t frame_index = 0;
  while (!stop_) {
    sleep_until_monotonic(next_ns);
    next_ns += period_ns;
    if (monotonic_ns() > next_ns) next_ns = monotonic_ns() + period_ns;  // fell a frame behind: drop it
    TruthSample s = snapshot();
    Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
    T_world_body.linear() = s.q_world_body.toRotationMatrix();
    T_world_body.translation() = s.position_m;
    const int64_t t0 = monotonic_ns();
    camera_.render_from_body(T_world_body, s.t_s, &frame, false, s.agents_t_s);
    node_.health().record_ms("render", 1e-6 * static_cast<double>(monotonic_ns() - t0));
    fill_depth_image(frame, s.stamp_ns, &image);
    depth_pub_.publish(image);
    info_pub_.publish(make_camera_info(camera_.config().intrinsics, s.stamp_ns));
    fill_true_obstacles(world_, s, frame_index++, &obstacles);
    obstacles_pub_.publish(obstacles);
  }
}

void SimProcess::publish_truth() {
  kestrel_msgs::msg::SimTruth msg;
  fill_truth(world_, snapshot(), params_.vehicle_radius_m, world_.spec().name, &msg);
  truth_pub_.publish(msg);
}

}  // namespace kestrel::sim
