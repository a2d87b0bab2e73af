#include "kestrel/sim/depth_camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "frame_kernels.hpp"
#include "gaussian_table.hpp"
#include "rng.hpp"

namespace kestrel::sim {

namespace {

constexpr double kNearClipM = 1e-6;  // projection clips primitives at this optical depth
constexpr double kCutoffSigmas = 5.0;

// The world direction of the ray through a pixel, R (a, b, 1), written out so every render
// method computes bit-identical rays.
inline Eigen::Vector3d pixel_direction(const Eigen::Matrix3d& R, double a, double b) {
  return Eigen::Vector3d(R(0, 0) * a + R(0, 1) * b + R(0, 2), R(1, 0) * a + R(1, 1) * b + R(1, 2),
                         R(2, 0) * a + R(2, 1) * b + R(2, 2));
}

struct Candidate {
  FrameKernel kernel;
  double z_min = 0.0;  // no surface point of it is nearer (optical z)
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
};

// The pixel rectangle covering the projection of a convex hull of 8 corners (bit 0: x, bit 1:
// y, bit 2: z, as a box's corners), clipped at the near plane; false if nothing of it is
// between the near plane and the cutoff or it misses the image.
bool project_corners(const std::array<Eigen::Vector3d, 8>& world_corners, const Eigen::Matrix3d& R_cw,
                     const Eigen::Vector3d& o, const PinholeCamera& cam, double cutoff, Candidate* c) {
  std::array<Eigen::Vector3d, 8> p;
  double z_lo = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i) {
    p[i] = R_cw * (world_corners[i] - o);
    z_lo = std::min(z_lo, p[i].z());
  }
  if (z_lo > cutoff) return false;
  double u_lo = 1e300, u_hi = -1e300, v_lo = 1e300, v_hi = -1e300;
  bool any = false;
  auto add = [&](const Eigen::Vector3d& q) {
    const double u = cam.fx * q.x() / q.z() + cam.cx, v = cam.fy * q.y() / q.z() + cam.cy;
    u_lo = std::min(u_lo, u);
    u_hi = std::max(u_hi, u);
    v_lo = std::min(v_lo, v);
    v_hi = std::max(v_hi, v);
    any = true;
  };
  for (int i = 0; i < 8; ++i) {
    if (p[i].z() >= kNearClipM) add(p[i]);
    for (int bit = 1; bit < 8; bit <<= 1) {  // each edge once, from its lower-index corner
      const int j = i | bit;
      if (j == i) continue;
      const bool in_i = p[i].z() >= kNearClipM, in_j = p[j].z() >= kNearClipM;
      if (in_i == in_j) continue;
      const double s = (kNearClipM - p[i].z()) / (p[j].z() - p[i].z());
      Eigen::Vector3d q = p[i] + s * (p[j] - p[i]);
      q.z() = kNearClipM;
      add(q);
    }
  }
  if (!any) return false;
  c->z_min = z_lo < kNearClipM ? 0.0 : z_lo;
  // One pixel of margin for rounding; pixel centres are at integer coordinates.
  const double big = 1e9;
  c->x0 = static_cast<int>(std::max(0.0, std::floor(std::max(u_lo, -big)) - 1.0));
  c->x1 = static_cast<int>(std::min(cam.width - 1.0, std::ceil(std::min(u_hi, big)) + 1.0));
  c->y0 = static_cast<int>(std::max(0.0, std::floor(std::max(v_lo, -big)) - 1.0));
  c->y1 = static_cast<int>(std::min(cam.height - 1.0, std::ceil(std::min(v_hi, big)) + 1.0));
  return c->x0 <= c->x1 && c->y0 <= c->y1;
}

std::array<Eigen::Vector3d, 8> corners_of(const Aabb& b) {
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i)
    out[i] = Eigen::Vector3d((i & 1) ? b.max.x() : b.min.x(), (i & 2) ? b.max.y() : b.min.y(),
                             (i & 4) ? b.max.z() : b.min.z());
  return out;
}

std::array<Eigen::Vector3d, 8> corners_of(const StaticObstacle& o) {
  if (o.kind != StaticObstacle::Kind::kBox) return corners_of(o.bounds());
  const double c = std::cos(o.box.yaw_rad), s = std::sin(o.box.yaw_rad);
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d l((i & 1) ? o.box.half_extents.x() : -o.box.half_extents.x(),
                            (i & 2) ? o.box.half_extents.y() : -o.box.half_extents.y(),
                            (i & 4) ? o.box.half_extents.z() : -o.box.half_extents.z());
    out[i] = o.box.center + Eigen::Vector3d(c * l.x() - s * l.y(), s * l.x() + c * l.y(), l.z());
  }
  return out;
}

// The view frustum as inward planes (n, d), n.x + d >= 0 inside: four sides through the
// camera centre (one pixel wider than the image), the camera plane and the cutoff.
std::vector<Eigen::Vector4d> frustum_planes(const Eigen::Matrix3d& R, const Eigen::Vector3d& o, const PinholeCamera& cam,
                                            double cutoff) {
  const double a_lo = (-1.0 - cam.cx) / cam.fx, a_hi = (cam.width - cam.cx) / cam.fx;
  const double b_lo = (-1.0 - cam.cy) / cam.fy, b_hi = (cam.height - cam.cy) / cam.fy;
  const Eigen::Vector3d normals_c[5] = {{1, 0, -a_lo}, {-1, 0, a_hi}, {0, 1, -b_lo}, {0, -1, b_hi}, {0, 0, 1}};
  std::vector<Eigen::Vector4d> planes;
  for (const auto& nc : normals_c) {
    const Eigen::Vector3d n = R * nc;
    planes.emplace_back(n.x(), n.y(), n.z(), -n.dot(o));
  }
  const Eigen::Vector3d forward = R.col(2);
  planes.emplace_back(-forward.x(), -forward.y(), -forward.z(), cutoff + forward.dot(o));
  return planes;
}

bool aabb_outside(const Aabb& b, const std::vector<Eigen::Vector4d>& planes) {
  for (const auto& pl : planes) {
    const Eigen::Vector3d c((pl.x() >= 0 ? b.max.x() : b.min.x()), (pl.y() >= 0 ? b.max.y() : b.min.y()),
                            (pl.z() >= 0 ? b.max.z() : b.min.z()));
    if (pl.head<3>().dot(c) + pl.w() < 0.0) return true;
  }
  return false;
}

}  // namespace

DepthCamera::DepthCamera(const World& world, DepthCameraConfig config) : world_(&world), config_(std::move(config)) {
  config_.validate();
  cutoff_m_ = config_.max_range_m;
  if (config_.noise.enabled) cutoff_m_ += kCutoffSigmas * config_.noise.sigma_m(config_.max_range_m, config_.intrinsics.fx);
  gaussian_table();  // build it now rather than inside the first frame
}

namespace {

// The floor's depth in every pixel (the half-space z <= 0; t = 0 when the camera is below it).
void draw_floor(const Eigen::Matrix3d& R, const Eigen::Vector3d& o, const std::vector<double>& a,
                const std::vector<double>& b, std::vector<double>* z) {
  const int W = static_cast<int>(a.size()), H = static_cast<int>(b.size());
  for (int v = 0; v < H; ++v) {
    double* row = z->data() + static_cast<std::size_t>(v) * W;
    const double rz = R(2, 1) * b[v] + R(2, 2);
    for (int u = 0; u < W; ++u) {
      if (o.z() <= 0.0) {
        row[u] = 0.0;
        continue;
      }
      const double dz = R(2, 0) * a[u] + rz;
      if (dz < 0.0) {
        const double th = -o.z() / dz;
        if (th < row[u]) row[u] = th;
      }
    }
  }
}

template <FrameKernel::Kind K>
void draw_as(const FrameKernel& k, int x0, int x1, int y0, int y1, double z_min, const std::vector<double>& a,
             const std::vector<double>& b, std::vector<double>* z) {
  const int W = static_cast<int>(a.size());
  for (int v = y0; v <= y1; ++v) {
    double* row = z->data() + static_cast<std::size_t>(v) * W;
    const FrameKernel::Row r = k.row(b[v]);
    for (int u = x0; u <= x1; ++u) {
      if (row[u] <= z_min) continue;
      double th;
      if (k.depth<K>(a[u], r, &th) && th < row[u]) row[u] = th;
    }
  }
}

// One primitive into the depth buffer over a pixel rectangle, skipping pixels already nearer
// than z_min (its nearest possible depth).
void draw(const FrameKernel& k, int x0, int x1, int y0, int y1, double z_min, const std::vector<double>& a,
          const std::vector<double>& b, std::vector<double>* z) {
  using Kind = FrameKernel::Kind;
  switch (k.kind()) {
    case Kind::kBox: return draw_as<Kind::kBox>(k, x0, x1, y0, y1, z_min, a, b, z);
    case Kind::kCylinder: return draw_as<Kind::kCylinder>(k, x0, x1, y0, y1, z_min, a, b, z);
    case Kind::kEllipsoid: return draw_as<Kind::kEllipsoid>(k, x0, x1, y0, y1, z_min, a, b, z);
    default: return draw_as<Kind::kContainsCamera>(k, x0, x1, y0, y1, z_min, a, b, z);
  }
}

}  // namespace

void DepthCamera::render_true(const Eigen::Isometry3d& T_world_camera, double t, RenderMethod method,
                              DepthFrame* frame) const {
  const PinholeCamera& cam = config_.intrinsics;
  const int W = cam.width, H = cam.height;
  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d o = T_world_camera.translation();
  const double cutoff = cutoff_m_;
  std::vector<double>& z = frame->scratch;
  z.assign(static_cast<std::size_t>(W) * H, cutoff);
  std::vector<double> a(W), b(H);
  for (int u = 0; u < W; ++u) a[u] = (u - cam.cx) / cam.fx;
  for (int v = 0; v < H; ++v) b[v] = (v - cam.cy) / cam.fy;
  const std::vector<AgentState> agents = world_->agent_states(t);
  const auto& obstacles = world_->static_obstacles();
  frame->static_candidates = frame->agent_candidates = 0;

  if (method == RenderMethod::kRayCast) {  // World::raycast per pixel: BVH traversal per ray
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const RayHit hit = world_->raycast(Ray{o, pixel_direction(R, a[u], b[v])}, cutoff, agents);
        if (hit.what != RayHit::What::kNone) z[static_cast<std::size_t>(v) * W + u] = hit.t;
      }
    return;
  }
  // The floor first: it fills much of the image and is the cheapest test.
  if (world_->floor()) draw_floor(R, o, a, b, &z);
  if (method == RenderMethod::kBruteForce) {  // every primitive over every pixel, same kernels
    const double none = -std::numeric_limits<double>::infinity();
    for (const auto& obstacle : obstacles) draw(FrameKernel::of(obstacle, R, o), 0, W - 1, 0, H - 1, none, a, b, &z);
    for (const auto& s : agents) draw(FrameKernel::of(s, R, o), 0, W - 1, 0, H - 1, none, a, b, &z);
    return;
  }
  // Candidates: static obstacles through the BVH frustum query, agents by their boxes.
  const Eigen::Matrix3d R_cw = R.transpose();
  const auto planes = frustum_planes(R, o, cam, cutoff);
  std::vector<Candidate> candidates;
  world_->static_bvh().inside_planes(planes, [&](int i) {
    Candidate c;
    if (!project_corners(corners_of(obstacles[i]), R_cw, o, cam, cutoff, &c)) return;
    c.kernel = FrameKernel::of(obstacles[i], R, o);
    candidates.push_back(c);
    ++frame->static_candidates;
  });
  for (const AgentState& s : agents) {
    Aabb box;
    box.min = s.position - s.semi_axes;
    box.max = s.position + s.semi_axes;
    if (aabb_outside(box, planes)) continue;
    Candidate c;
    if (!project_corners(corners_of(box), R_cw, o, cam, cutoff, &c)) continue;
    c.kernel = FrameKernel::of(s, R, o);
    candidates.push_back(c);
    ++frame->agent_candidates;
  }
  // Front to back, so a pixel already nearer than a primitive's nearest point skips it. The
  // bound is lowered by a relative 1e-9 so rounding in the kernels can never beat it.
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.z_min < y.z_min; });
  for (const Candidate& c : candidates) draw(c.kernel, c.x0, c.x1, c.y0, c.y1, c.z_min * (1.0 - 1e-9) - 1e-12, a, b, &z);
}

void DepthCamera::render(const Eigen::Isometry3d& T_world_camera, double t, DepthFrame* frame, bool keep_true_depth,
                         RenderMethod method, std::optional<double> agents_t) const {
  const PinholeCamera& cam = config_.intrinsics;
  const std::size_t n = static_cast<std::size_t>(cam.width) * cam.height;
  frame->width = cam.width;
  frame->height = cam.height;
  render_true(T_world_camera, agents_t.value_or(t), method, frame);
  const std::vector<double>& z = frame->scratch;
  if (keep_true_depth) {
    frame->true_depth_m.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      frame->true_depth_m[i] = z[i] >= cutoff_m_ ? std::numeric_limits<float>::infinity() : static_cast<float>(z[i]);
  }
  frame->depth_mm.resize(n);
  uint16_t* out = frame->depth_mm.data();
  const StereoNoise& nz = config_.noise;
  const float* gauss = gaussian_table();
  uint64_t t_bits;
  std::memcpy(&t_bits, &t, sizeof t_bits);
  const uint64_t frame_key = mix64(nz.seed ^ mix64(t_bits));
  const double sigma_scale = nz.subpixel_disparity_px / (cam.fx * nz.baseline_m);  // sigma = scale z^2
  const uint32_t dropout_threshold =
      static_cast<uint32_t>(std::min(nz.dropout_rate * 4294967296.0, 4294967295.0));  // of 2^32
  const double lo = config_.min_range_m, hi = config_.max_range_m;
  for (std::size_t i = 0; i < n; ++i) {
    double d = z[i];
    if (d >= cutoff_m_ || d <= 0.0) {
      out[i] = 0;
      continue;
    }
    if (nz.enabled) {
      const uint64_t h = mix64(frame_key + (i + 1) * 0x9E3779B97F4A7C15ULL);
      d += sigma_scale * d * d * gauss[h >> (64 - kGaussianTableBits)];
      if (static_cast<uint32_t>(h) < dropout_threshold) {
        out[i] = 0;
        continue;
      }
    }
    if (d < lo || d > hi) {
      out[i] = 0;
      continue;
    }
    // d is in [min, max] range (<= 65 m): round half up to whole millimetres, at least 1.
    out[i] = static_cast<uint16_t>(std::max(1, static_cast<int>(d * 1000.0 + 0.5)));
  }
}

void DepthCamera::render_from_body(const Eigen::Isometry3d& T_world_body, double t, DepthFrame* frame,
                                   bool keep_true_depth, std::optional<double> agents_t) const {
  render(T_world_body * config_.T_body_camera, t, frame, keep_true_depth, RenderMethod::kRasterize, agents_t);
}

std::vector<uint16_t> DepthCamera::render(const Eigen::Isometry3d& T_world_camera, double t) const {
  DepthFrame frame;
  render(T_world_camera, t, &frame);
  return std::move(frame.depth_mm);
}

}  // namespace kestrel::sim
