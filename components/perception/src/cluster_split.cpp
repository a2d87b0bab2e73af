#include "kestrel/perception/cluster_split.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel::perception {

namespace {

bool moving(const std::vector<std::uint32_t>& part, const std::vector<PointVote>& votes, double min_share) {
  int voters = 0, dynamic = 0;
  for (std::uint32_t i : part) {
    voters += votes[i] == PointVote::kStatic || votes[i] == PointVote::kDynamic;
    dynamic += votes[i] == PointVote::kDynamic;
  }
  return voters > 0 && dynamic >= min_share * voters;
}

}  // namespace

int split_merged_clusters(const std::vector<Eigen::Vector3f>& points, const std::vector<PointVote>& votes,
                          const std::vector<BodyPrior>& bodies, const SplitConfig& config,
                          std::vector<std::vector<std::uint32_t>>* clusters) {
  if (!config.enabled || bodies.empty()) return 0;
  int splits = 0;
  const std::size_t original = clusters->size();
  std::vector<int> owner;
  std::vector<std::vector<std::uint32_t>> parts;
  for (std::size_t c = 0; c < original; ++c) {
    std::vector<std::uint32_t>& members = (*clusters)[c];
    // Which bodies reach into this cluster at all, and who owns each point.
    owner.assign(members.size(), -1);
    parts.assign(bodies.size(), {});
    bool any = false;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const Eigen::Vector3d p = points[members[k]].cast<double>();
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        const BodyPrior& body = bodies[b];
        const double r = (p - body.center).head<2>().norm();
        if (r > body.radius_m + config.margin_m) continue;
        if (std::abs(p.z() - body.center.z()) > body.half_height_m + config.margin_m) continue;
        const double score = r / (body.radius_m + config.margin_m);
        if (score < best) {
          best = score;
          owner[k] = static_cast<int>(b);
        }
      }
      if (owner[k] >= 0) {
        parts[owner[k]].push_back(members[k]);
        any = true;
      }
    }
    if (!any) continue;
    // Only moving parts of at least min_points are split off; the rest stays.
    for (auto& part : parts) {
      if (static_cast<int>(part.size()) < config.min_points || !moving(part, votes, config.min_dynamic_share)) part.clear();
    }
    std::vector<std::uint32_t> rest;
    for (std::size_t k = 0; k < members.size(); ++k) {
      if (owner[k] < 0 || parts[owner[k]].empty()) rest.push_back(members[k]);
    }
    int claimed = 0;
    for (const auto& part : parts) claimed += static_cast<int>(part.size()) >= config.min_points;
    // Nothing to split: one body owns (nearly) everything, or nobody owns enough.
    if (claimed == 0 || (claimed == 1 && static_cast<int>(rest.size()) < config.min_points)) continue;
    ++splits;
    bool first = true;
    auto emit = [&](std::vector<std::uint32_t>&& part) {
      if (first) {
        members = std::move(part);
        first = false;
      } else {
        clusters->push_back(std::move(part));
      }
    };
    for (auto& part : parts) {
      if (static_cast<int>(part.size()) < config.min_points) continue;
      if (static_cast<int>(rest.size()) < config.min_points && !rest.empty()) {
        part.insert(part.end(), rest.begin(), rest.end());  // a crumb of rest joins the first body
        rest.clear();
      }
      emit(std::move(part));
    }
    if (!rest.empty()) emit(std::move(rest));
  }
  return splits;
}

}  // namespace kestrel::perception
