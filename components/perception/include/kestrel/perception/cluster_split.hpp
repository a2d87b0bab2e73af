// Track-guided splitting of merged clusters (an addition to paper §III-A). DBSCAN joins a
// walker to whatever it touches — the box it walks past, a wall, another walker — and the
// merged cluster's centroid, votes and extent then belong to neither. A dynamic track seen
// within the last max_lost_s knows where its body is now (the filter's prediction and its size):
// the points of a cluster inside that body (radius + margin horizontally, half height +
// margin vertically; the nearest body when several claim a point) are split off as the
// track's own cluster, the rest stays one cluster — but only if the claimed part is moving:
// at least min_dynamic_share of its points able to vote (motion_voting.hpp) voted dynamic. A
// prediction resting on a pillar therefore cannot carve a ghost out of it, and without votes
// (no reference frame yet) nothing is split.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "kestrel/perception/motion_voting.hpp"

namespace kestrel::perception {

struct BodyPrior {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // predicted, world
  double radius_m = 0.3;
  double half_height_m = 0.9;
};

struct SplitConfig {
  bool enabled = true;
  double margin_m = 0.15;  // added to the body's radius and half height
  int min_points = 5;      // a part smaller than this is not split off (and a rest that small joins the body)
  double min_dynamic_share = 0.3;  // of the claimed part's voters, to split it off
  double max_lost_s = 0.5;         // a track lost up to this long still claims its body
};

// clusters: member lists (indices into points), changed in place; new clusters are appended.
// votes: one per point (MotionVoter::vote_points). Returns how many clusters were split.
int split_merged_clusters(const std::vector<Eigen::Vector3f>& points, const std::vector<PointVote>& votes,
                          const std::vector<BodyPrior>& bodies, const SplitConfig& config,
                          std::vector<std::vector<std::uint32_t>>* clusters);

}  // namespace kestrel::perception
