#include "kestrel/planning/cost_terms.hpp"

namespace kestrel::planning {

double smoothness_cost(const ControlPoints& q, double dt, ControlPoints* grad, double weight) {
  const int n = static_cast<int>(q.size());
  const double inv2 = 1.0 / (dt * dt);
  const double inv3 = inv2 / dt;
  double cost = 0.0;
  for (int i = 0; i + 2 < n; ++i) {
    const Eigen::Vector3d a = (q[i] - 2.0 * q[i + 1] + q[i + 2]) * inv2;
    cost += a.squaredNorm();
    if (grad) {
      const Eigen::Vector3d g = (2.0 * weight * inv2) * a;
      (*grad)[i] += g;
      (*grad)[i + 1] -= 2.0 * g;
      (*grad)[i + 2] += g;
    }
  }
  for (int i = 0; i + 3 < n; ++i) {
    const Eigen::Vector3d j = (q[i + 3] - 3.0 * q[i + 2] + 3.0 * q[i + 1] - q[i]) * inv3;
    cost += j.squaredNorm();
    if (grad) {
      const Eigen::Vector3d g = (2.0 * weight * inv3) * j;
      (*grad)[i] -= g;
      (*grad)[i + 1] += 3.0 * g;
      (*grad)[i + 2] -= 3.0 * g;
      (*grad)[i + 3] += g;
    }
  }
  return weight * cost;
}

double feasibility_cost(const ControlPoints& q, double dt, double vm, double am, ControlPoints* grad,
                        double weight) {
  const int n = static_cast<int>(q.size());
  const double inv1 = 1.0 / dt;
  const double inv2 = inv1 * inv1;
  double cost = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const Eigen::Vector3d v = (q[i + 1] - q[i]) * inv1;
    const double x = v.squaredNorm() - vm * vm;
    if (x <= 0.0) continue;
    cost += penalty_g(x);
    if (grad) {
      const Eigen::Vector3d g = (weight * penalty_g_derivative(x) * 2.0 * inv1) * v;
      (*grad)[i + 1] += g;
      (*grad)[i] -= g;
    }
  }
  for (int i = 0; i + 2 < n; ++i) {
    const Eigen::Vector3d a = (q[i] - 2.0 * q[i + 1] + q[i + 2]) * inv2;
    const double x = a.squaredNorm() - am * am;
    if (x <= 0.0) continue;
    cost += penalty_g(x);
    if (grad) {
      const Eigen::Vector3d g = (weight * penalty_g_derivative(x) * 2.0 * inv2) * a;
      (*grad)[i] += g;
      (*grad)[i + 1] -= 2.0 * g;
      (*grad)[i + 2] += g;
    }
  }
  return weight * cost;
}

double static_cost(const ControlPoints& q, const std::vector<Anchor>& anchors, ControlPoints* grad,
                   double weight) {
  double cost = 0.0;
  for (const Anchor& an : anchors) {
    const double x = (q[an.index] - an.point).dot(an.direction);
    if (x <= 0.0) continue;
    cost += penalty_g(x);
    if (grad) (*grad)[an.index] += (weight * penalty_g_derivative(x)) * an.direction;
  }
  return weight * cost;
}

double dynamic_cost(const ControlPoints& q, const std::vector<DynamicPair>& pairs, ControlPoints* grad,
                    double weight) {
  double cost = 0.0;
  for (const DynamicPair& pr : pairs) {
    const Eigen::Vector3d x = q[pr.index] - pr.center;
    const Eigen::Vector3d tx = pr.theta * x;
    const double y = 1.0 - x.dot(tx);
    if (y <= 0.0) continue;
    cost += penalty_g(y);
    if (grad) (*grad)[pr.index] -= (weight * penalty_g_derivative(y) * 2.0) * tx;
  }
  return weight * cost;
}

}  // namespace kestrel::planning
