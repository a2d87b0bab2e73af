#include "agent_motion.hpp"

#include <cmath>

#include "arena.hpp"
#include "rng.hpp"

namespace kestrel::sim {

namespace {

using Piece = Agent::Piece;

constexpr double kChunkS = 2.0;                // constant-velocity motion is produced 2 s at a time
constexpr int kMaxContactsPerAdvance = 1000;   // beyond this the agent is wedged and stops

Eigen::Vector2d at(const Eigen::Vector2d& p0, const Eigen::Vector2d& v, const Eigen::Vector2d& a, double t) {
  return p0 + v * t + 0.5 * t * t * a;
}

// Moves a disc through the arena, reflecting velocity and acceleration at each contact, and
// records the pieces of its trajectory.
struct Mover {
  const AgentArena::Impl* arena = nullptr;
  double radius = 0.0, height = 0.0;
  double t = 0.0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero(), a = Eigen::Vector2d::Zero();

  void push(std::vector<Piece>* out) const {
    if (!out->empty()) {
      Piece& last = out->back();
      if (last.a.isZero() && a.isZero() && last.v == v) return;  // the same straight line goes on
      if (last.t0 == t) {
        last = Piece{t, p, v, a};
        return;
      }
    }
    out->push_back(Piece{t, p, v, a});
  }

  void advance_to(double t_end, std::vector<Piece>* out) {
    push(out);
    int contacts = 0;
    while (t < t_end) {
      Contact c;
      if (!first_contact(*arena, radius, height, p, v, a, t_end - t, &c)) break;
      p = at(p, v, a, c.tau);
      v += a * c.tau;
      t += c.tau;
      // Rounding must not leave the centre outside the bounds it just touched.
      for (int k = 0; k < 2; ++k) p[k] = std::min(std::max(p[k], arena->min_xy[k] + radius), arena->max_xy[k] - radius);
      v -= 2.0 * v.dot(c.normal) * c.normal;
      a -= 2.0 * a.dot(c.normal) * c.normal;
      if (++contacts > kMaxContactsPerAdvance) {
        v.setZero();
        a.setZero();
      }
      push(out);
    }
    if (t < t_end) {
      const double dt = t_end - t;
      p = at(p, v, a, dt);
      v += a * dt;
    }
    t = t_end;
  }
};

Mover make_mover(const AgentSpec& spec, const AgentArena& arena, const Eigen::Vector2d& v) {
  Mover m;
  m.arena = &arena.impl();
  m.radius = spec.footprint_radius();
  m.height = spec.size_m.z();
  m.p = spec.start_xy;
  m.v = v;
  return m;
}

class ConstantVelocityGenerator : public Agent::Generator {
 public:
  ConstantVelocityGenerator(const AgentSpec& spec, const AgentArena& arena, const ConstantVelocityMotion& m)
      : arena_(arena), mover_(make_mover(spec, arena_, m.velocity_mps)) {}
  double extend(std::vector<Piece>* out) override {
    ++chunk_;
    mover_.advance_to(kChunkS * chunk_, out);
    return mover_.t;
  }

 private:
  AgentArena arena_;  // keeps the shared plan alive
  Mover mover_;
  long chunk_ = 0;
};

class StopAndGoGenerator : public Agent::Generator {
 public:
  StopAndGoGenerator(const AgentSpec& spec, const AgentArena& arena, const StopAndGoMotion& m)
      : arena_(arena), mover_(make_mover(spec, arena_, m.velocity_mps)), motion_(m), walk_v_(m.velocity_mps) {
    offset_ = -m.phase_s;  // cycle k starts walking at offset_ + k * cycle
    walking_ = m.phase_s < m.go_s;
    if (!walking_) mover_.v.setZero();
  }
  double extend(std::vector<Piece>* out) override {
    const double cycle = motion_.go_s + motion_.stop_s;
    const double phase_end = offset_ + cycle * cycle_ + (walking_ ? motion_.go_s : cycle);
    const double target = std::min(phase_end, mover_.t + kChunkS);
    mover_.advance_to(target, out);
    if (mover_.t >= phase_end) {
      if (walking_) {
        walk_v_ = mover_.v;  // the direction after any bounce
        mover_.v.setZero();
      } else {
        mover_.v = walk_v_;
        ++cycle_;
      }
      walking_ = !walking_;
      mover_.push(out);
    }
    return mover_.t;
  }

 private:
  AgentArena arena_;
  Mover mover_;
  StopAndGoMotion motion_;
  Eigen::Vector2d walk_v_;
  double offset_ = 0.0;
  long cycle_ = 0;
  bool walking_ = true;
};

class RandomAccelerationGenerator : public Agent::Generator {
 public:
  RandomAccelerationGenerator(const AgentSpec& spec, const AgentArena& arena, const RandomAccelerationMotion& m)
      : arena_(arena), mover_(make_mover(spec, arena_, m.initial_velocity_mps)), motion_(m), rng_(m.seed) {}
  double extend(std::vector<Piece>* out) override {
    const double T = motion_.segment_s;
    mover_.a = draw_acceleration(mover_.v, T);
    ++segment_;
    mover_.advance_to(T * segment_, out);
    return mover_.t;
  }

 private:
  bool speed_in_range(const Eigen::Vector2d& v, const Eigen::Vector2d& a, double T) const {
    // |v + a t| is convex in t: its maximum is at an end, its minimum at an end or the vertex.
    const double lo = motion_.speed_min_mps, hi = motion_.speed_max_mps;
    const double end = (v + a * T).norm();
    if (end < lo || end > hi) return false;
    const double a2 = a.squaredNorm();
    if (a2 > 0.0) {
      const double t_min = -v.dot(a) / a2;
      if (t_min > 0.0 && t_min < T && (v + a * t_min).norm() < lo) return false;
    }
    return true;
  }
  Eigen::Vector2d draw_acceleration(const Eigen::Vector2d& v, double T) {
    for (int attempt = 0; attempt < 32; ++attempt) {
      const double heading = rng_.uniform(0.0, 2.0 * M_PI);
      const double magnitude = rng_.uniform(motion_.accel_min_mps2, motion_.accel_max_mps2);
      const Eigen::Vector2d a(magnitude * std::cos(heading), magnitude * std::sin(heading));
      if (speed_in_range(v, a, T)) return a;
    }
    ++fallbacks;
    return Eigen::Vector2d::Zero();
  }

  AgentArena arena_;
  Mover mover_;
  RandomAccelerationMotion motion_;
  Rng rng_;
  long segment_ = 0;
};

class WaypointGenerator : public Agent::Generator {
 public:
  explicit WaypointGenerator(const WaypointMotion& m) : motion_(m) {}
  double extend(std::vector<Piece>* out) override {
    const auto& w = motion_.waypoints;
    const int n = static_cast<int>(w.size());
    if (n == 1) {  // standing at its only waypoint
      if (out->empty()) out->push_back(Piece{0.0, w[0], Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()});
      t_ += kChunkS;
      return t_;
    }
    int next;
    if (motion_.cyclic) {
      next = (index_ + 1) % n;
    } else {
      if (index_ + step_ < 0 || index_ + step_ >= n) step_ = -step_;
      next = index_ + step_;
    }
    const Eigen::Vector2d leg = w[next] - w[index_];
    const double duration = leg.norm() / motion_.speed_mps;
    out->push_back(Piece{t_, w[index_], leg / duration, Eigen::Vector2d::Zero()});
    t_ += duration;
    if (motion_.dwell_s > 0.0) {
      out->push_back(Piece{t_, w[next], Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()});
      t_ += motion_.dwell_s;
    }
    index_ = next;
    return t_;
  }

 private:
  WaypointMotion motion_;
  double t_ = 0.0;
  int index_ = 0;
  int step_ = 1;
};

}  // namespace

std::unique_ptr<Agent::Generator> make_generator(const AgentSpec& spec, const AgentArena& arena) {
  if (const auto* m = std::get_if<ConstantVelocityMotion>(&spec.motion))
    return std::make_unique<ConstantVelocityGenerator>(spec, arena, *m);
  if (const auto* m = std::get_if<StopAndGoMotion>(&spec.motion))
    return std::make_unique<StopAndGoGenerator>(spec, arena, *m);
  if (const auto* m = std::get_if<RandomAccelerationMotion>(&spec.motion))
    return std::make_unique<RandomAccelerationGenerator>(spec, arena, *m);
  return std::make_unique<WaypointGenerator>(std::get<WaypointMotion>(spec.motion));
}

}  // namespace kestrel::sim
