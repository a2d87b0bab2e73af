#include "kestrel/perception/tracker.hpp"

#include <algorithm>
#include <stdexcept>

namespace kestrel::perception {

const FootprintBox* Track::footprint_at(double stamp_s) const {
  for (auto it = history.rbegin(); it != history.rend(); ++it) {
    if (it->stamp_s == stamp_s) return &*it;
    if (it->stamp_s < stamp_s) break;
  }
  return nullptr;
}

Tracker::Tracker(const TrackerConfig& config) : config_(config) {
  if (!(config.gate_m > 0.0)) throw std::invalid_argument("Tracker: gate_m must be positive");
  if (!(config.gate_growth_mps >= 0.0)) throw std::invalid_argument("Tracker: gate_growth_mps must be >= 0");
  if (!(config.lost_timeout_s >= 0.0)) throw std::invalid_argument("Tracker: lost_timeout_s must be >= 0");
  if (!(config.history_s >= 0.0)) throw std::invalid_argument("Tracker: history_s must be >= 0");
  if (config.min_hits_for_prior < 1) throw std::invalid_argument("Tracker: min_hits_for_prior must be >= 1");
  if (!(config.max_speed_mps >= 0.0)) throw std::invalid_argument("Tracker: max_speed_mps must be >= 0");
}

bool Tracker::size_consistent(const Track& t, const ClusterMeasurement& m) const {
  const double r = config_.size_gate_ratio, margin = config_.size_gate_margin_m;
  if (!(r > 0.0)) return true;
  const Eigen::Vector2d track = t.size.size();
  const double radius_seen = m.radius_seen, half_height_seen = 0.5 * (m.z_top - m.z_bottom);
  // A whole view must match in size; a cut-off one may only be smaller.
  const double radius_slack = r * track.x() + margin, height_slack = r * track.y() + margin;
  if (radius_seen > track.x() + radius_slack) return false;
  if (half_height_seen > track.y() + height_slack) return false;
  if (m.radius_valid && radius_seen < track.x() - radius_slack) return false;
  if (m.height_valid && half_height_seen < track.y() - height_slack) return false;
  return true;
}

void Tracker::update(double stamp, const std::vector<ClusterMeasurement>& clusters, std::vector<int>* track_of_cluster) {
  // 1. Propagate every filter to now (lost ones too: that is what finds them again).
  for (Track& t : tracks_) {
    t.filter.predict(stamp);
    t.cluster = -1;
  }
  associate(stamp, clusters, track_of_cluster);  // 2.
  update_associated(stamp, clusters);            // 3.
  drop_expired(stamp, track_of_cluster);         // 4.
  start_tracks(stamp, clusters, track_of_cluster);  // 5.
}

// Every cluster inside track k's gate goes into pairs_ with its distance. A cluster cut off by
// the border or an occluder is measured with the track's size (its centroid alone can be half a
// body off), and an axis it says nothing about does not count.
void Tracker::gate_track(int k, double stamp, const std::vector<ClusterMeasurement>& clusters) {
  const bool propagated = config_.association == TrackerConfig::Association::kPropagated;
  const double unseen_var = 0.25 * config_.measurement.unobserved_noise_m * config_.measurement.unobserved_noise_m;
  const Track& t = tracks_[k];
  const Eigen::Vector3d reference = propagated ? t.filter.position() : t.last_measured;
  const double lost_s = stamp - t.last_seen_s;
  const double gate = config_.gate_m + (propagated ? config_.gate_growth_mps * lost_s : 0.0);
  // A lost track may also have turned: anywhere within max_speed of where it was last seen.
  const double reacquire_gate = config_.gate_m + config_.max_speed_mps * lost_s;
  const bool mature = t.size_known(config_.min_hits_for_prior, config_.min_whole_views);
  // Only a lost track is held to it: a walker half hidden at an occluder's edge can vote
  // static (its visible sliver lies where its body was), but a track found again after a gap
  // must be found on something that moves.
  const bool moving = t.lost && config_.motion_gate_speed_mps > 0.0 &&
                      t.filter.velocity().head<2>().norm() > config_.motion_gate_speed_mps;
  for (int c = 0; c < static_cast<int>(clusters.size()); ++c) {
    const ClusterMeasurement* m = &clusters[c];
    if (propagated && mature && !size_consistent(t, *m)) continue;
    if (propagated && moving && m->voters >= 20 && m->dynamic_votes < 0.1 * m->voters) continue;
    ClusterMeasurement with_prior;
    if (propagated && mature && !(m->radius_valid && m->height_valid)) {
      with_prior = *m;
      const Eigen::Vector2d prior = t.size.size();
      estimate_center(config_.measurement, &prior, &with_prior);
      m = &with_prior;
    }
    Eigen::Vector3d delta = m->center - reference;
    if (m->covariance(2, 2) >= unseen_var) delta.z() = 0.0;
    double d = delta.norm();
    if (propagated && t.lost) {
      Eigen::Vector3d from_last = m->center - t.last_measured;
      if (m->covariance(2, 2) >= unseen_var) from_last.z() = 0.0;
      if (from_last.norm() <= reacquire_gate) d = std::min(d, std::max(from_last.norm(), gate));
    }
    if (d <= gate || (propagated && t.lost && d <= reacquire_gate)) pairs_.push_back({d, c, k});
  }
}

// 2. Every (cluster, track) pair inside the gate, closest first, taken greedily.
void Tracker::associate(double stamp, const std::vector<ClusterMeasurement>& clusters,
                        std::vector<int>* track_of_cluster) {
  pairs_.clear();
  for (int k = 0; k < static_cast<int>(tracks_.size()); ++k) gate_track(k, stamp, clusters);
  std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    if (a.track != b.track) return a.track < b.track;  // deterministic ties
    return a.cluster < b.cluster;
  });
  track_of_cluster->assign(clusters.size(), -1);
  for (const Pair& p : pairs_) {
    if ((*track_of_cluster)[p.cluster] != -1 || tracks_[p.track].cluster != -1) continue;
    (*track_of_cluster)[p.cluster] = p.track;
    tracks_[p.track].cluster = p.cluster;
  }
}

// 3. Update the associated tracks; mark the others lost.
void Tracker::update_associated(double stamp, const std::vector<ClusterMeasurement>& clusters) {
  for (Track& t : tracks_) {
    if (t.cluster < 0) {
      t.lost = true;
      continue;
    }
    ClusterMeasurement m = clusters[t.cluster];
    const bool whole = m.radius_valid && m.height_valid;
    if (!whole && t.size_known(config_.min_hits_for_prior, config_.min_whole_views)) {
      const Eigen::Vector2d prior = t.size.size();
      estimate_center(config_.measurement, &prior, &m);
    }
    t.filter.update(m.center, m.covariance);
    t.filter.limit_horizontal_speed(config_.max_speed_mps);
    t.size.update(m.size, stamp, m.radius_valid, m.height_valid);
    if (stamp - t.last_seen_s > config_.doubt_after_lost_s) t.classification.doubt();
    t.lost = false;
    t.last_seen_s = stamp;
    t.last_measured = m.center;
    t.point_count = m.point_count;
    ++t.hits;
    if (whole) ++t.whole_views;
    t.history.push_back(m.footprint);
  }
}

// 4. Drop tracks lost too long (the baseline drops them at once), and old footprints; the
// cluster-to-track indices follow the tracks that stay.
void Tracker::drop_expired(double stamp, std::vector<int>* track_of_cluster) {
  const bool propagated = config_.association == TrackerConfig::Association::kPropagated;
  std::vector<int> new_index(tracks_.size(), -1);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    Track& t = tracks_[k];
    const bool expired = t.lost && (!propagated || stamp - t.last_seen_s > config_.lost_timeout_s);
    if (expired) continue;
    while (!t.history.empty() && t.history.front().stamp_s < stamp - config_.history_s) t.history.pop_front();
    new_index[k] = static_cast<int>(kept);
    if (kept != k) tracks_[kept] = std::move(t);
    ++kept;
  }
  tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(kept), tracks_.end());
  for (int& k : *track_of_cluster) {
    if (k >= 0) k = new_index[k];
  }
}

// 5. A new track for every cluster nobody claimed.
void Tracker::start_tracks(double stamp, const std::vector<ClusterMeasurement>& clusters,
                           std::vector<int>* track_of_cluster) {
  for (int c = 0; c < static_cast<int>(clusters.size()); ++c) {
    if ((*track_of_cluster)[c] != -1) continue;
    const ClusterMeasurement& m = clusters[c];
    ManoeuvreFilter filter(config_.kalman, m.center, m.covariance, stamp);
    Track t{next_id_++,
            filter,
            SizeFilter(config_.kalman, m.size, stamp),
            stamp,
            stamp,
            false,
            1,
            (m.radius_valid && m.height_valid) ? 1u : 0u,
            c,
            m.center,
            m.point_count,
            {m.footprint},
            ClassState{},
            Eigen::Vector3d::UnitX()};
    (*track_of_cluster)[c] = static_cast<int>(tracks_.size());
    tracks_.push_back(std::move(t));
  }
}

}  // namespace kestrel::perception
