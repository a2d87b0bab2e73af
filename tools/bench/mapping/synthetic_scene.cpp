#include "synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace kestrel::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPersonHalf[3] = {0.25, 0.25, 0.9};

// Entry distance of the ray c + t d into box b (t >= 0), or infinity.
double ray_box(const Eigen::Vector3d& c, const Eigen::Vector3d& inv_d, const Box& b) {
  double t0 = 0.0, t1 = kInf;
  for (int k = 0; k < 3; ++k) {
    double ta = (b.lo[k] - c[k]) * inv_d[k], tb = (b.hi[k] - c[k]) * inv_d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 ? t0 : kInf;
}

bool boxes_meet(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Box& b) {
  return (lo.array() <= b.hi.array()).all() && (hi.array() >= b.lo.array()).all();
}

}  // namespace

SyntheticScene::SyntheticScene(const SceneConfig& config)
    : config_(config), camera_(PinholeCamera::d455_848x480()), noise_rng_(config.seed * 7919u + 1u) {
  std::mt19937 rng(config.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Eigen::Vector2d centre = config.room_m.head<2>() / 2.0;
  while (static_cast<int>(pillars_.size()) < config.pillars) {
    const Eigen::Vector2d p(2.0 + u01(rng) * (config.room_m.x() - 4.0), 2.0 + u01(rng) * (config.room_m.y() - 4.0));
    const double r = (p - centre).norm();
    if (std::abs(r - config.flight_radius_m) < 1.3) continue;  // keep the flight path clear
    const double w = 0.3 + 0.9 * u01(rng), d = 0.3 + 0.9 * u01(rng), h = 0.8 + 2.2 * u01(rng);
    pillars_.push_back({Eigen::Vector3d(p.x() - w / 2, p.y() - d / 2, 0.0), Eigen::Vector3d(p.x() + w / 2, p.y() + d / 2, h)});
  }
  // People beside the flight path ahead of the vehicle (which starts at angle 0, counter-clockwise),
  // alternately outside and inside the circle, walking along it.
  for (int i = 0; i < config.people; ++i) {
    const double angle = 0.6 + 0.45 * i;
    const double radius = config.flight_radius_m + (i % 2 == 0 ? 1.6 : -1.6);
    Person person;
    person.start = centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    person.direction = Eigen::Vector2d(-std::sin(angle), std::cos(angle)) * (i % 2 == 0 ? 1.0 : -1.0);
    person.leg_m = 3.0;
    people_.push_back(person);
  }
}

Box SyntheticScene::person_at(int i, double t) const {
  const Person& p = people_[static_cast<std::size_t>(i)];
  const double walked = std::max(0.0, t - config_.stand_s) * config_.person_speed_mps;
  const double phase = std::fmod(walked, 2.0 * p.leg_m);
  const double s = phase <= p.leg_m ? phase : 2.0 * p.leg_m - phase;
  const Eigen::Vector2d xy = p.start + s * p.direction;
  const Eigen::Vector3d c(xy.x(), xy.y(), kPersonHalf[2]);
  const Eigen::Vector3d half(kPersonHalf[0], kPersonHalf[1], kPersonHalf[2]);
  return {c - half, c + half};
}

bool SyntheticScene::static_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
  if ((lo.array() <= 0.0).any() || (hi.array() >= config_.room_m.array()).any()) return true;  // the shell
  for (const Box& b : pillars_) {
    if (boxes_meet(lo, hi, b)) return true;
  }
  return false;
}

Frame SyntheticScene::frame(int index) {
  const double t = index / config_.frame_rate_hz;
  const Eigen::Vector2d centre = config_.room_m.head<2>() / 2.0;
  const double omega = config_.flight_speed_mps / config_.flight_radius_m;
  const double a = omega * t;
  Frame f;
  f.vehicle_m = Eigen::Vector3d(centre.x() + config_.flight_radius_m * std::cos(a),
                                centre.y() + config_.flight_radius_m * std::sin(a), config_.flight_altitude_m);
  const double yaw = a + M_PI / 2.0;  // along the velocity
  const Eigen::Matrix3d R_world_body = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d T_body_camera = camera_extrinsic(Eigen::Vector3d(0.1, 0.0, 0.05), 0.0, 0.0, 0.0);
  const Eigen::Matrix3d R_world_camera = R_world_body * T_body_camera.linear();
  const Eigen::Vector3d c = f.vehicle_m + R_world_body * T_body_camera.translation();

  std::vector<Box> people;
  for (int i = 0; i < config_.people; ++i) people.push_back(person_at(i, t));

  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    int dynamic = 0;
  };
  std::unordered_map<std::uint64_t, Cell> cells;
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double inv_leaf = 1.0 / config_.voxel_filter_m;
  for (int v = 0; v < camera_.height; v += config_.pixel_step) {
    for (int u = 0; u < camera_.width; u += config_.pixel_step) {
      const Eigen::Vector3d d = R_world_camera * camera_.ray(u + 0.5, v + 0.5);  // optical z = 1: t is depth
      const Eigen::Vector3d inv_d = d.cwiseInverse();
      // Inside the room: the exit distance through the shell.
      double depth = kInf;
      for (int k = 0; k < 3; ++k) {
        if (d[k] > 0) depth = std::min(depth, (config_.room_m[k] - c[k]) * inv_d[k]);
        if (d[k] < 0) depth = std::min(depth, -c[k] * inv_d[k]);
      }
      for (const Box& b : pillars_) depth = std::min(depth, ray_box(c, inv_d, b));
      bool dynamic = false;
      for (const Box& b : people) {
        const double tb = ray_box(c, inv_d, b);
        if (tb < depth) {
          depth = tb;
          dynamic = true;
        }
      }
      depth += config_.depth_noise_per_m2 * depth * depth * gauss(noise_rng_);
      if (!(depth > 0.2 && depth < config_.sensor_cutoff_m)) continue;  // D455: no return
      ++f.raw_points;
      const Eigen::Vector3d p = c + d * depth;
      const std::uint64_t key = (static_cast<std::uint64_t>(std::floor(p.x() * inv_leaf) + 100000) << 42) |
                                (static_cast<std::uint64_t>(std::floor(p.y() * inv_leaf) + 100000) << 21) |
                                static_cast<std::uint64_t>(std::floor(p.z() * inv_leaf) + 100000);
      Cell& cell = cells[key];
      cell.sum += p;
      ++cell.count;
      cell.dynamic += dynamic;
    }
  }
  f.scan.frame_index = static_cast<std::uint32_t>(index);
  f.scan.stamp_s = t;
  f.scan.sensor_origin_m = c;
  f.scan.max_range_m = config_.max_range_m;
  for (const auto& [key, cell] : cells) {
    if (cell.count < 2) continue;
    f.scan.points_m.push_back((cell.sum / cell.count).cast<float>());
    f.scan.classes.push_back(2 * cell.dynamic > cell.count ? mapping::PointClass::kDynamic
                                                           : mapping::PointClass::kStatic);
  }

  f.obstacles.frame_index = f.scan.frame_index;
  f.obstacles.stamp_s = t;
  const double dt = 1.0 / config_.frame_rate_hz;
  for (int i = 0; i < config_.people; ++i) {
    mapping::TrackedObstacle ob;
    ob.id = static_cast<std::uint32_t>(i + 1);
    const bool dynamic = t - config_.stand_s >= config_.classify_delay_s;
    ob.classification = dynamic ? mapping::PointClass::kDynamic : mapping::PointClass::kUnknown;
    ob.class_final = dynamic;
    const Box now = person_at(i, t);
    const Box before = person_at(i, t - dt);
    ob.ellipsoid.position = (now.lo + now.hi) / 2.0;
    ob.ellipsoid.velocity = ((now.lo + now.hi) - (before.lo + before.hi)) / (2.0 * dt);
    ob.ellipsoid.semi_axes = (now.hi - now.lo) / 2.0 + Eigen::Vector3d::Constant(0.3);  // + inflation r
    ob.ellipsoid.stamp = t;
    for (int k = std::max(0, index - config_.history_frames + 1); k <= index; ++k) {
      const Box b = person_at(i, k * dt);
      ob.history.push_back({k * dt, (b.lo + b.hi) / 2.0, (b.hi - b.lo) / 2.0});
    }
    f.obstacles.obstacles.push_back(ob);
  }
  return f;
}

}  // namespace kestrel::bench
