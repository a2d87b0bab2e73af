#include "kestrel/planning/bspline_fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::planning {

void boundary_control_points(const BoundaryState& s, double dt, Eigen::Vector3d* q0, Eigen::Vector3d* q1,
                             Eigen::Vector3d* q2) {
  // p = (Q0 + 4 Q1 + Q2) / 6, v = (Q2 - Q0) / (2 dt), a = (Q0 - 2 Q1 + Q2) / dt^2.
  *q1 = s.position - s.acceleration * (dt * dt / 6.0);
  *q0 = *q1 - s.velocity * dt + s.acceleration * (dt * dt / 2.0);
  *q2 = *q1 + s.velocity * dt + s.acceleration * (dt * dt / 2.0);
}

std::vector<Eigen::Vector3d> fit_knot_points(const std::vector<Eigen::Vector3d>& knot_points,
                                             const BoundaryState& start, const BoundaryState& end, double dt) {
  const int n = static_cast<int>(knot_points.size()) + 2;  // control points
  if (n < 7) throw std::invalid_argument("fit_knot_points: need at least 5 knot points (7 control points)");
  std::vector<Eigen::Vector3d> q(n);
  boundary_control_points(start, dt, &q[0], &q[1], &q[2]);
  // The end triple, read backwards (the relations are symmetric under time reversal with -v).
  BoundaryState rev = end;
  rev.velocity = -end.velocity;
  boundary_control_points(rev, dt, &q[n - 1], &q[n - 2], &q[n - 3]);

  const int m = n - 6;  // free control points Q3..Q_{n-4}
  if (m == 0) return q;
  // Knot k = 1..n-4 involves Q_k, Q_{k+1}, Q_{k+2}; rows are knots, columns free points.
  const int rows = n - 4;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, m);
  Eigen::MatrixXd b(rows, 3);
  for (int r = 0; r < rows; ++r) {
    const int k = r + 1;
    Eigen::Vector3d rhs = 6.0 * knot_points[k];
    const int idx[3] = {k, k + 1, k + 2};
    const double w[3] = {1.0, 4.0, 1.0};
    for (int c = 0; c < 3; ++c) {
      const int i = idx[c];
      if (i >= 3 && i <= n - 4)
        a(r, i - 3) = w[c];
      else
        rhs -= w[c] * q[i];
    }
    b.row(r) = rhs.transpose();
  }
  const Eigen::MatrixXd x = (a.transpose() * a).ldlt().solve(a.transpose() * b);
  for (int i = 0; i < m; ++i) q[i + 3] = x.row(i).transpose();
  return q;
}

FittedBspline fit_path(const KinodynamicPath& path, const BoundaryState& start, int num_control_points,
                       double min_knot_span_s) {
  if (num_control_points < 7) throw std::invalid_argument("fit_path: num_control_points must be >= 7");
  const double total = path.duration();
  if (!(total >= 1e-3)) throw std::invalid_argument("fit_path: path too short");
  int n = num_control_points;
  if (min_knot_span_s > 0.0 && total / (n - 3) < min_knot_span_s)
    n = std::max(7, static_cast<int>(std::floor(total / min_knot_span_s)) + 3);
  FittedBspline out;
  out.knot_span_s = total / (n - 3);
  std::vector<Eigen::Vector3d> knots(n - 2);
  for (int k = 0; k < n - 2; ++k) knots[k] = path.position_at(k * out.knot_span_s);
  BoundaryState end;
  path.state_at(total, &end.position, &end.velocity, &end.acceleration);
  BoundaryState s = start;
  s.position = knots.front();  // the path starts at the start state's position by construction
  out.control_points = fit_knot_points(knots, s, end, out.knot_span_s);
  return out;
}

}  // namespace kestrel::planning
