// One simulated flight for the perception benchmarks: a kestrel_sim world (scenario + seed),
// its D455 depth renderer with noise on, and a scripted flight through it, delivering what a
// real vehicle would: odometry at odometry_hz (a little ahead of each image, as a flight
// controller's stream is) and depth frames at the camera's rate, stamped with sim time.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/perception/pose_buffer.hpp"
#include "kestrel/perception/types.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"
#include "kestrel/evaluation/scripted_flight.hpp"

namespace kestrel::perception::bench {

using evaluation::FlightOptions;
using evaluation::ScriptedFlight;

class SimFlightRun {
 public:
  // camera_config: a sim camera YAML (config/sim_camera.yaml) or "" for the defaults.
  SimFlightRun(const std::string& scenario, std::uint32_t seed, const FlightOptions& flight,
               const std::string& camera_config, double odometry_hz = 100.0)
      : world_(sim::load_world(scenario, seed)),
        camera_config_(camera_config.empty() ? sim::DepthCameraConfig{} : sim::DepthCameraConfig::load(camera_config)),
        flight_(world_, flight),
        odometry_dt_(1.0 / odometry_hz) {
    camera_config_.noise.enabled = true;
    camera_config_.noise.seed = seed;
    camera_ = std::make_unique<sim::DepthCamera>(world_, camera_config_);
  }

  const sim::World& world() const { return world_; }
  const sim::DepthCameraConfig& camera_config() const { return camera_config_; }
  const ScriptedFlight& flight() const { return flight_; }
  int frame_count() const { return static_cast<int>(flight_.duration_s() * camera_config_.rate_hz); }
  double stamp(int k) const { return k / camera_config_.rate_hz; }

  // Odometry samples from where the last call stopped up to `until` (inclusive).
  std::vector<StampedPose> odometry_until(double until) {
    std::vector<StampedPose> out;
    while (next_odometry_s_ <= until + 1e-9) {
      const Eigen::Isometry3d T = flight_.pose(next_odometry_s_);
      out.push_back({next_odometry_s_, T.translation(), Eigen::Quaterniond(T.linear())});
      next_odometry_s_ += odometry_dt_;
    }
    return out;
  }

  // Renders frame k into the run's buffer and returns a view of it.
  DepthImageView render(int k) {
    const double t = stamp(k);
    camera_->render_from_body(flight_.pose(t), t, &frame_);
    return DepthImageView::dense(frame_.depth_mm, frame_.width, frame_.height, t);
  }

 private:
  sim::World world_;
  sim::DepthCameraConfig camera_config_;
  ScriptedFlight flight_;
  std::unique_ptr<sim::DepthCamera> camera_;
  sim::DepthFrame frame_;
  double odometry_dt_;
  double next_odometry_s_ = 0.0;
};

}  // namespace kestrel::perception::bench
