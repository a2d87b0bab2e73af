// Dynamic/static voting of one cluster against a reference frame delta seconds older
// (paper §III-B).
//
// Each point p of the cluster (world frame) is moved into the reference camera. It may vote
// only if the reference camera saw that place: p must project inside the reference image
// with a depth in [min_depth_m, max_depth_m] less the search radius (field-of-view overlap; the
// reference range may reach beyond the current cloud's, so that an obstacle approached at
// speed was seen delta ago), and must not have been
// hidden there — if p lies more than occlusion_margin_m behind the reference depth at its
// pixel, something else was in front of it and p is excluded, unless that something was the
// cluster's own body delta seconds ago (self-occlusion, from the tracking history: the
// occluding reference point lies inside the track's footprint at the reference frame).
// A voter votes dynamic when the reference cloud holds no point within v_d * delta of it
// (its nearest-neighbour speed d / delta exceeds v_d).
//
// The reference cloud is the dense, unfiltered back-projection of the reference depth image
// (every reference_stride-th pixel with a depth in [min_depth_m, max_depth_m]). Two exact ways to ask "any reference point
// within r of p?" give the same answer:
//  - kKdTree: the paper's way, a nanoflann kd-tree over that cloud, built once per reference;
//  - kImage:  the depth image as its own spatial index: every reference point within r of p
//    projects into the image box of the ball |x - p| <= r, so only the pixels of that box are
//    tested. No tree to build (the build of a 100 000-point tree costs more than this whole
//    pipeline's budget), and a static point usually finds its match at the first pixel.
// Not thread safe.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"
#include "kestrel/perception/types.hpp"

namespace kestrel::perception {

struct VotingConfig {
  enum class Index { kImage, kKdTree };
  Index index = Index::kImage;
  double dynamic_speed_mps = 0.2;   // v_d
  double occlusion_margin_m = 0.1;  // epsilon
  int reference_stride = 1;         // pixels of the dense reference cloud
  double self_footprint_margin_m = 0.1;
  double min_depth_m = 0.3;         // the reference cloud's depth range
  double max_depth_m = 6.0;
};

// A processed frame kept as the reference for the frames delta seconds later.
struct ReferenceFrame {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  PinholeCamera camera;
  std::vector<std::uint16_t> depth_mm;  // width * height, row-major
};

// One point's vote before its cluster is known: occluded points wait for their cluster's track
// to tell whether the occluder was the track's own body.
enum class PointVote : std::uint8_t { kOutside, kOccluded, kStatic, kDynamic };

struct VoteResult {
  std::uint32_t points = 0;         // points offered
  std::uint32_t outside_fov = 0;    // not seen by the reference camera
  std::uint32_t occluded = 0;       // hidden by something else at the reference time
  std::uint32_t self_occluded = 0;  // hidden only by the track itself: still votes
  std::uint32_t voters = 0;
  std::uint32_t dynamic_votes = 0;
};

class MotionVoter {
 public:
  explicit MotionVoter(const VotingConfig& config);  // throws std::invalid_argument
  ~MotionVoter();

  // Sets the reference (which must outlive its use); builds the kd-tree when that index is
  // chosen.
  void set_reference(const ReferenceFrame* reference);

  // Votes the given points (indices into points_world) of one cluster. delta_s: current
  // stamp - reference stamp (> 0); the radius is v_d * delta_s. own_footprint: the
  // cluster's track footprint at the reference stamp, or nullptr.
  VoteResult vote(const std::vector<Eigen::Vector3f>& points_world, const std::vector<std::uint32_t>& indices,
                  double delta_s, const FootprintBox* own_footprint);

  // The same in two steps, as the pipeline uses it: every point once per frame (votes and,
  // for occluded points, the occluder's world position), then per cluster.
  void vote_points(const std::vector<Eigen::Vector3f>& points_world, double delta_s, std::vector<PointVote>* votes,
                   std::vector<Eigen::Vector3f>* occluders);
  VoteResult tally(const std::vector<Eigen::Vector3f>& points_world, const std::vector<std::uint32_t>& indices,
                   const std::vector<PointVote>& votes, const std::vector<Eigen::Vector3f>& occluders, double delta_s,
                   const FootprintBox* own_footprint);

 private:
  PointVote vote_point(const Eigen::Vector3f& p_world, double radius, Eigen::Vector3f* occluder) const;
  bool any_reference_within(const Eigen::Vector3d& p_ref_camera, const Eigen::Vector3f& p_world, double radius) const;

  struct KdIndex;
  VotingConfig config_;
  const ReferenceFrame* reference_ = nullptr;
  Eigen::Isometry3d T_camera_world_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<KdIndex> kd_;
  std::vector<PointVote> scratch_votes_;
  std::vector<Eigen::Vector3f> scratch_occluders_;
};

}  // namespace kestrel::perception
