#include "kestrel/perception/motion_voting.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kd_tree.hpp"

namespace kestrel::perception {
struct MotionVoter::KdIndex {
  std::vector<Eigen::Vector3f> cloud;
  detail::PointCloudAdaptor adaptor;
  std::unique_ptr<detail::KdTree3f> tree;
};

MotionVoter::MotionVoter(const VotingConfig& config) : config_(config) {
  if (!(config.dynamic_speed_mps > 0.0)) throw std::invalid_argument("MotionVoter: dynamic_speed_mps must be positive");
  if (!(config.occlusion_margin_m >= 0.0)) throw std::invalid_argument("MotionVoter: occlusion_margin_m must be >= 0");
  if (config.reference_stride < 1) throw std::invalid_argument("MotionVoter: reference_stride must be >= 1");
  if (!(config.min_depth_m > 0.0) || !(config.max_depth_m > config.min_depth_m)) {
    throw std::invalid_argument("MotionVoter: need 0 < min_depth_m < max_depth_m");
  }
}

MotionVoter::~MotionVoter() = default;

void MotionVoter::set_reference(const ReferenceFrame* reference) {
  reference_ = reference;
  if (reference == nullptr) return;
  T_camera_world_ = reference->T_world_camera.inverse();
  if (config_.index != VotingConfig::Index::kKdTree) return;
  if (!kd_) kd_ = std::make_unique<KdIndex>();
  kd_->cloud.clear();
  const PinholeCamera& cam = reference->camera;
  const auto min_mm = static_cast<std::uint32_t>(std::ceil(config_.min_depth_m * 1000.0));
  const auto max_mm = static_cast<std::uint32_t>(std::floor(config_.max_depth_m * 1000.0));
  const int s = config_.reference_stride;
  for (int j = 0; j < cam.height; j += s) {
    for (int i = 0; i < cam.width; i += s) {
      const std::uint32_t d = reference->depth_mm[static_cast<std::size_t>(j) * cam.width + i];
      if (d < min_mm || d > max_mm) continue;
      const Eigen::Vector3d p = reference->T_world_camera * cam.back_project(i, j, 0.001 * d);
      kd_->cloud.push_back(p.cast<float>());
    }
  }
  kd_->tree = detail::build_kd_tree(&kd_->adaptor, &kd_->cloud);
}

bool MotionVoter::any_reference_within(const Eigen::Vector3d& q, const Eigen::Vector3f& p_world, double r) const {
  if (config_.index == VotingConfig::Index::kKdTree) {
    detail::AnyWithinSet set(static_cast<float>(r * r));
    kd_->tree->findNeighbors(set, p_world.data(), nanoflann::SearchParams(32, 0.0f, false));
    return set.found();
  }
  const ReferenceFrame& ref = *reference_;
  const PinholeCamera& cam = ref.camera;
  const double r_sq = r * r;
  const auto min_mm = static_cast<std::uint32_t>(std::ceil(config_.min_depth_m * 1000.0));
  const auto max_mm = static_cast<std::uint32_t>(std::floor(config_.max_depth_m * 1000.0));
  const int s = config_.reference_stride;
  auto within = [&](int i, int j) {
    const std::uint32_t d = ref.depth_mm[static_cast<std::size_t>(j) * cam.width + i];
    if (d < min_mm || d > max_mm) return false;
    const double z = 0.001 * d;
    const double dx = (i - cam.cx) / cam.fx * z - q.x();
    const double dy = (j - cam.cy) / cam.fy * z - q.y();
    const double dz = z - q.z();
    return dx * dx + dy * dy + dz * dz <= r_sq;
  };
  // The ball lies in the box q +- r; its image lies between the extreme projections of the
  // box's corners (u = fx X / Z + cx is monotone in X and in Z on each side).
  const double z_near = std::max(q.z() - r, 1e-3);
  const double z_far = q.z() + r;
  auto extremes = [](double a0, double a1, double z0, double z1, double f, double c, double* lo, double* hi) {
    const double v[4] = {f * a0 / z0 + c, f * a0 / z1 + c, f * a1 / z0 + c, f * a1 / z1 + c};
    *lo = *std::min_element(v, v + 4);
    *hi = *std::max_element(v, v + 4);
  };
  double u_lo, u_hi, v_lo, v_hi;
  extremes(q.x() - r, q.x() + r, z_near, z_far, cam.fx, cam.cx, &u_lo, &u_hi);
  extremes(q.y() - r, q.y() + r, z_near, z_far, cam.fy, cam.cy, &v_lo, &v_hi);
  const int i0 = static_cast<int>(std::ceil(std::max(u_lo, 0.0) / s)) * s;
  const int j0 = static_cast<int>(std::ceil(std::max(v_lo, 0.0) / s)) * s;
  const int i1 = static_cast<int>(std::floor(std::min(u_hi, cam.width - 1.0)));
  const int j1 = static_cast<int>(std::floor(std::min(v_hi, cam.height - 1.0)));
  if (i0 > i1 || j0 > j1) return false;
  // A static point usually matches the reference pixel it projects to: try that one first.
  const double uc = cam.fx * q.x() / q.z() + cam.cx;
  const double vc = cam.fy * q.y() / q.z() + cam.cy;
  const int ic = std::clamp(static_cast<int>(std::lround(uc / s)) * s, i0, i1 - (i1 - i0) % s);
  const int jc = std::clamp(static_cast<int>(std::lround(vc / s)) * s, j0, j1 - (j1 - j0) % s);
  if (within(ic, jc)) return true;
  for (int j = j0; j <= j1; j += s) {
    for (int i = i0; i <= i1; i += s) {
      if (within(i, j)) return true;
    }
  }
  return false;
}

PointVote MotionVoter::vote_point(const Eigen::Vector3f& p, double radius, Eigen::Vector3f* occluder) const {
  const ReferenceFrame& ref = *reference_;
  const PinholeCamera& cam = ref.camera;
  const Eigen::Vector3d q = T_camera_world_ * p.cast<double>();
  // Seen by the reference camera, with the whole search ball inside the reference cloud's range.
  if (q.z() < config_.min_depth_m + radius || q.z() > config_.max_depth_m - radius) return PointVote::kOutside;
  const long i = std::lround(cam.fx * q.x() / q.z() + cam.cx);
  const long j = std::lround(cam.fy * q.y() / q.z() + cam.cy);
  if (i < 0 || j < 0 || i >= cam.width || j >= cam.height) return PointVote::kOutside;
  const std::uint32_t d_mm = ref.depth_mm[static_cast<std::size_t>(j) * cam.width + i];
  if (d_mm != 0 && q.z() - 0.001 * d_mm > config_.occlusion_margin_m) {
    *occluder = (ref.T_world_camera * cam.back_project(i, j, 0.001 * d_mm)).cast<float>();
    return PointVote::kOccluded;
  }
  return any_reference_within(q, p, radius) ? PointVote::kStatic : PointVote::kDynamic;
}

void MotionVoter::vote_points(const std::vector<Eigen::Vector3f>& points, double delta_s, std::vector<PointVote>* votes,
                              std::vector<Eigen::Vector3f>* occluders) {
  if (reference_ == nullptr) throw std::logic_error("MotionVoter::vote_points before set_reference");
  if (!(delta_s > 0.0)) throw std::invalid_argument("MotionVoter::vote_points: delta_s must be positive");
  const double radius = config_.dynamic_speed_mps * delta_s;
  votes->resize(points.size());
  occluders->resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) (*votes)[k] = vote_point(points[k], radius, &(*occluders)[k]);
}

VoteResult MotionVoter::tally(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint32_t>& indices,
                              const std::vector<PointVote>& votes, const std::vector<Eigen::Vector3f>& occluders,
                              double delta_s, const FootprintBox* own) {
  VoteResult result;
  const double radius = config_.dynamic_speed_mps * delta_s;
  Eigen::Vector3f own_lo = Eigen::Vector3f::Zero();
  Eigen::Vector3f own_hi = Eigen::Vector3f::Zero();
  if (own != nullptr) {
    own_lo = (own->center_m - own->half_extent_m).cast<float>() - Eigen::Vector3f::Constant(config_.self_footprint_margin_m);
    own_hi = (own->center_m + own->half_extent_m).cast<float>() + Eigen::Vector3f::Constant(config_.self_footprint_margin_m);
  }
  for (std::uint32_t index : indices) {
    ++result.points;
    switch (votes[index]) {
      case PointVote::kOutside:
        ++result.outside_fov;
        break;
      case PointVote::kStatic:
        ++result.voters;
        break;
      case PointVote::kDynamic:
        ++result.voters;
        ++result.dynamic_votes;
        break;
      case PointVote::kOccluded: {
        const Eigen::Vector3f& o = occluders[index];
        const bool self = own != nullptr && (o.array() >= own_lo.array()).all() && (o.array() <= own_hi.array()).all();
        if (!self) {
          ++result.occluded;
          break;
        }
        // Hidden only by its own body delta ago: it votes after all.
        ++result.self_occluded;
        ++result.voters;
        const Eigen::Vector3d q = T_camera_world_ * points[index].cast<double>();
        if (!any_reference_within(q, points[index], radius)) ++result.dynamic_votes;
        break;
      }
    }
  }
  return result;
}

VoteResult MotionVoter::vote(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint32_t>& indices,
                             double delta_s, const FootprintBox* own) {
  if (reference_ == nullptr) throw std::logic_error("MotionVoter::vote before set_reference");
  if (!(delta_s > 0.0)) throw std::invalid_argument("MotionVoter::vote: delta_s must be positive");
  const double radius = config_.dynamic_speed_mps * delta_s;
  // Only the given points: votes and occluders indexed like points, filled where asked.
  scratch_votes_.resize(points.size());
  scratch_occluders_.resize(points.size());
  for (std::uint32_t index : indices) {
    scratch_votes_[index] = vote_point(points[index], radius, &scratch_occluders_[index]);
  }
  return tally(points, indices, scratch_votes_, scratch_occluders_, delta_s, own);
}

}  // namespace kestrel::perception
