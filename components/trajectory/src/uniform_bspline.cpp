#include "kestrel/trajectory/uniform_bspline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kestrel::trajectory {
namespace {

constexpr int kMaxDegree = 7;

void check_shape(std::size_t n, int degree, double knot_span_s, double start_time_s) {
  if (degree < 1 || degree > kMaxDegree)
    throw std::invalid_argument("UniformBspline: degree must be in [1, 7], got " + std::to_string(degree));
  if (!(knot_span_s > 0.0) || !std::isfinite(knot_span_s))
    throw std::invalid_argument("UniformBspline: knot span must be positive and finite");
  if (!std::isfinite(start_time_s)) throw std::invalid_argument("UniformBspline: start time must be finite");
  if (n < static_cast<std::size_t>(degree) + 1)
    throw std::invalid_argument("UniformBspline: need at least degree + 1 = " + std::to_string(degree + 1) +
                                " control points, got " + std::to_string(n));
}

template <class T>
std::vector<std::vector<T>> derivative_pyramid(std::vector<T> q, int degree, double dt) {
  std::vector<std::vector<T>> out;
  out.reserve(degree + 1);
  out.push_back(std::move(q));
  for (int k = 1; k <= degree; ++k) {
    const std::vector<T>& prev = out.back();
    std::vector<T> d(prev.size() - 1);
    for (std::size_t i = 0; i + 1 < prev.size(); ++i) d[i] = (prev[i + 1] - prev[i]) / dt;
    out.push_back(std::move(d));
  }
  return out;
}

// De Boor's algorithm on uniform knots. With knots t_m = m - q (in knot spans) and the
// parameter in segment s at fraction u, the blending factor of level r, slot j reduces to
// (u + q - j) / (q + 1 - r), independent of s.
template <class T>
T de_boor(const std::vector<T>& cps, int q, int num_segments, double t_rel_spans) {
  int s = static_cast<int>(std::floor(t_rel_spans));
  s = std::clamp(s, 0, num_segments - 1);
  const double u = t_rel_spans - s;
  T d[kMaxDegree + 1];
  for (int j = 0; j <= q; ++j) d[j] = cps[s + j];
  for (int r = 1; r <= q; ++r) {
    for (int j = q; j >= r; --j) {
      const double alpha = (u + q - j) / static_cast<double>(q + 1 - r);
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[q];
}

template <class T>
T evaluate_impl(const std::vector<std::vector<T>>& pyramid, int degree, double dt, double start, double t,
                int k, const T& zero) {
  if (k < 0) throw std::invalid_argument("UniformBspline: negative derivative order");
  if (k > degree) return zero;
  const int n = static_cast<int>(pyramid[0].size());
  const int segments = n - degree;
  double rel = (t - start) / dt;
  if (!(rel >= 0.0)) rel = 0.0;  // also catches NaN t: evaluate at the start rather than read garbage
  rel = std::min(rel, static_cast<double>(segments));
  return de_boor(pyramid[k], degree - k, segments, rel);
}

}  // namespace

UniformBspline::UniformBspline(std::vector<Eigen::Vector3d> control_points, int degree, double knot_span_s,
                               double start_time_s)
    : degree_(degree), knot_span_s_(knot_span_s), start_time_s_(start_time_s) {
  check_shape(control_points.size(), degree, knot_span_s, start_time_s);
  for (const auto& q : control_points)
    if (!q.allFinite()) throw std::invalid_argument("UniformBspline: non-finite control point");
  control_points_ = derivative_pyramid(std::move(control_points), degree, knot_span_s);
}

Eigen::Vector3d UniformBspline::evaluate(double t, int k) const {
  return evaluate_impl(control_points_, degree_, knot_span_s_, start_time_s_, t, k,
                       Eigen::Vector3d(Eigen::Vector3d::Zero()));
}

const std::vector<Eigen::Vector3d>& UniformBspline::derivative_control_points(int k) const {
  static const std::vector<Eigen::Vector3d> kEmpty;
  if (k < 0 || k > degree_) return kEmpty;
  return control_points_[k];
}

double UniformBspline::control_point_time(int i) const {
  return start_time_s_ + (i - 0.5 * (degree_ - 1)) * knot_span_s_;
}

ScalarBspline::ScalarBspline(std::vector<double> control_points, int degree, double knot_span_s,
                             double start_time_s)
    : degree_(degree), knot_span_s_(knot_span_s), start_time_s_(start_time_s) {
  check_shape(control_points.size(), degree, knot_span_s, start_time_s);
  for (double q : control_points)
    if (!std::isfinite(q)) throw std::invalid_argument("ScalarBspline: non-finite control point");
  control_points_ = derivative_pyramid(std::move(control_points), degree, knot_span_s);
}

double ScalarBspline::evaluate(double t, int k) const {
  return evaluate_impl(control_points_, degree_, knot_span_s_, start_time_s_, t, k, 0.0);
}

}  // namespace kestrel::trajectory
