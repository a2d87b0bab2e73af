#include "kestrel/planning/kinodynamic_path.hpp"

#include <algorithm>

namespace kestrel::planning {

double KinodynamicPath::duration() const {
  double t = 0.0;
  for (const Primitive& pr : primitives) t += pr.duration_s;
  if (shot) t += shot->duration_s;
  return t;
}

void KinodynamicPath::state_at(double t, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a) const {
  t = std::max(0.0, t);
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const Primitive& pr = primitives[i];
    const bool last = (i + 1 == primitives.size()) && !shot;
    if (t <= pr.duration_s || last) {
      const double s = std::min(t, pr.duration_s);
      *p = pr.position + pr.velocity * s + 0.5 * pr.acceleration * s * s;
      *v = pr.velocity + pr.acceleration * s;
      *a = pr.acceleration;
      return;
    }
    t -= pr.duration_s;
  }
  if (shot) {
    const double s = std::min(t, shot->duration_s);
    *p = shot->position(s);
    *v = shot->velocity(s);
    *a = shot->acceleration(s);
    return;
  }
  *p = Eigen::Vector3d::Zero();
  *v = Eigen::Vector3d::Zero();
  *a = Eigen::Vector3d::Zero();
}

Eigen::Vector3d KinodynamicPath::position_at(double t) const {
  Eigen::Vector3d p, v, a;
  state_at(t, &p, &v, &a);
  return p;
}

}  // namespace kestrel::planning
