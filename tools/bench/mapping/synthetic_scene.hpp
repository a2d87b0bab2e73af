// A synthetic scene for the mapping benchmark, until the simulator library is wired in:
// a closed room with box pillars and walking people (standing first, then walking), seen by a
// D455-like pinhole camera on a vehicle flying a circle. Each frame is ray-cast per pixel
// (every pixel_step-th), given depth noise sigma = depth_noise_per_m2 * z^2 and a return
// cut-off, back-projected to the world and voxel-filtered as perception does (mean per 0.1 m
// cube, cubes with fewer than two points dropped). Obstacle lists come from the people's truth:
// dynamic once they have walked for classify_delay_s, with the last history_frames boxes.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "kestrel/common/camera.hpp"
#include "kestrel/mapping/inputs.hpp"

namespace kestrel::bench {

struct Box {
  Eigen::Vector3d lo, hi;
};

struct SceneConfig {
  unsigned seed = 1;
  Eigen::Vector3d room_m = Eigen::Vector3d(20.0, 20.0, 3.0);  // room spans [0, room]
  int pillars = 25;
  int people = 3;
  double person_speed_mps = 1.5;
  double stand_s = 1.0;             // people stand still this long first
  double classify_delay_s = 0.5;    // then perception calls them dynamic after this much walking
  int history_frames = 20;          // N_c (paper §V)
  double frame_rate_hz = 30.0;
  double flight_radius_m = 5.0;     // circle around the room centre
  double flight_speed_mps = 2.0;
  double flight_altitude_m = 1.5;
  int pixel_step = 2;               // cast every n-th pixel in u and v
  double sensor_cutoff_m = 8.0;     // no return beyond
  double max_range_m = 5.0;         // Scan::max_range_m: beyond clears only
  double depth_noise_per_m2 = 0.005;
  double voxel_filter_m = 0.1;
};

struct Frame {
  mapping::Scan scan;
  mapping::ObstacleList obstacles;
  Eigen::Vector3d vehicle_m;
  std::size_t raw_points = 0;  // before the voxel filter
};

class SyntheticScene {
 public:
  explicit SyntheticScene(const SceneConfig& config);
  Frame frame(int index);
  const std::vector<Box>& pillars() const { return pillars_; }
  const SceneConfig& config() const { return config_; }
  // Does anything static (room shell, pillars) meet the box [lo, hi]?
  bool static_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
  // The box a person occupies at time t.
  Box person_at(int person, double t) const;

 private:
  struct Person {
    Eigen::Vector2d start, direction;
    double leg_m;  // walks start -> start + leg * direction and back
  };
  SceneConfig config_;
  PinholeCamera camera_;
  std::vector<Box> pillars_;
  std::vector<Person> people_;
  std::mt19937 noise_rng_;
};

}  // namespace kestrel::bench
