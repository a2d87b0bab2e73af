#include "kestrel/sim/agents.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agent_motion.hpp"

namespace kestrel::sim {

Cylinder AgentState::cylinder() const {
  return Cylinder{position.head<2>(), semi_axes.x(), position.z() - semi_axes.z(), position.z() + semi_axes.z()};
}

MovingEllipsoid AgentState::moving_ellipsoid(double stamp) const {
  MovingEllipsoid e;
  e.position = position;
  e.velocity = velocity;
  e.semi_axes = semi_axes;
  if (shape == AgentShape::kCylinder) {
    // Smallest volume among x^2/A^2 + z^2/C^2 <= 1 containing the rim (r, h): A = sqrt(3/2) r,
    // C = sqrt(3) h (minimise A^2 C subject to r^2/A^2 + h^2/C^2 = 1).
    e.semi_axes = Eigen::Vector3d(std::sqrt(1.5) * semi_axes.x(), std::sqrt(1.5) * semi_axes.y(),
                                  std::sqrt(3.0) * semi_axes.z());
  }
  e.stamp = stamp;
  return e;
}

double AgentState::signed_distance(const Eigen::Vector3d& p) const {
  return shape == AgentShape::kEllipsoid ? sim::signed_distance(p, ellipsoid()) : sim::signed_distance(p, cylinder());
}

bool AgentState::intersect(const Ray& ray, double t_max, double* t) const {
  return shape == AgentShape::kEllipsoid ? sim::intersect(ray, ellipsoid(), t_max, t)
                                         : sim::intersect(ray, cylinder(), t_max, t);
}

Agent::Agent(AgentSpec spec, AgentArena arena) : spec_(std::move(spec)) {
  generator_ = make_generator(spec_, arena);
  std::lock_guard<std::mutex> lock(mutex_);
  extend_to(0.0);
}

Agent::~Agent() = default;

void Agent::extend_to(double t) const {
  if (!std::isfinite(t)) throw std::invalid_argument("Agent::state: time must be finite");
  while (pieces_.empty() || covered_until_s_ < t) covered_until_s_ = generator_->extend(&pieces_);
}

namespace {
const Agent::Piece& piece_at(const std::vector<Agent::Piece>& pieces, double t) {
  auto it = std::upper_bound(pieces.begin(), pieces.end(), t,
                             [](double time, const Agent::Piece& p) { return time < p.t0; });
  return it == pieces.begin() ? *it : *(it - 1);
}
}  // namespace

AgentState Agent::state(double t) const {
  if (!(t > 0.0)) t = 0.0;  // also NaN
  AgentState s;
  s.shape = spec_.shape;
  s.semi_axes = 0.5 * spec_.size_m;
  std::lock_guard<std::mutex> lock(mutex_);
  extend_to(t);
  const Piece& p = piece_at(pieces_, t);
  const double dt = t - p.t0;
  const Eigen::Vector2d xy = p.p0 + p.v * dt + 0.5 * dt * dt * p.a;
  const Eigen::Vector2d v = p.v + p.a * dt;
  s.position = Eigen::Vector3d(xy.x(), xy.y(), s.semi_axes.z());
  s.velocity = Eigen::Vector3d(v.x(), v.y(), 0.0);
  return s;
}

std::vector<Eigen::Vector3d> Agent::path(double t0, double t1) const {
  std::vector<Eigen::Vector3d> out;
  t0 = std::max(t0, 0.0);
  if (!(t1 > t0)) return out;
  std::vector<double> times{t0};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    extend_to(t1);
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
      const double begin = pieces_[i].t0;
      const double end = i + 1 < pieces_.size() ? pieces_[i + 1].t0 : covered_until_s_;
      if (end <= t0 || begin >= t1) continue;
      if (begin > t0) times.push_back(begin);
      if (!pieces_[i].a.isZero()) {
        const double lo = std::max(begin, t0), hi = std::min(end, t1);
        const int n = static_cast<int>(std::ceil((hi - lo) / 0.1));
        for (int k = 1; k < n; ++k) times.push_back(lo + (hi - lo) * k / n);
      }
    }
  }
  times.push_back(t1);
  out.reserve(times.size());
  for (double t : times) out.push_back(state(t).position);
  return out;
}

int Agent::accel_fallbacks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return generator_->fallbacks;
}

}  // namespace kestrel::sim
