// Occlusion-aware multi-object tracking (paper §III-A).
//
// Every frame: propagate every track's motion filter (an IMM of conservative and manoeuvre
// constant-velocity Kalman filters, motion_filter.hpp) to the frame's stamp first, then
// associate the clusters' measured centres to the propagated centres — greedy global
// nearest neighbour over all pairs within the gate, closest pair first — update the
// associated tracks, start a track for every unassociated cluster, and mark unassociated
// tracks lost: they keep propagating (so an occluded agent is found again where it went,
// not where it was) and are dropped once lost for longer than lost_timeout_s (t_d).
// A track whose size is known (min_hits_for_prior, min_whole_views) only takes clusters of its
// own size, and a moving track found again after a gap none whose points vote static: a
// walker's track must not slide onto the box it merged with, or a pillar it passed.
// The gate of a lost track widens by gate_growth_mps per second lost around its prediction;
// it may also be re-acquired anywhere within max_speed_mps x time lost of where it was last
// seen (a walker who turned behind an occluder), counted at no less than the gate's distance,
// so a cluster on the prediction still wins.
//
// Association::kPreviousFrame is the paper's comparison baseline (Eppenberger et al. /
// Lin et al.): clusters are matched to the previous frame's cluster centres, without
// propagation, and a track that misses one frame ends. Fig. 4 (right) of the paper shows
// why that swaps the identities of agents that cross.
//
// A cluster cut off by the image border or an occluder (ClusterMeasurement::radius_valid /
// height_valid false) is measured again with its track's size as prior, and its size does not
// update the track's size along the cut axis.
//
// Each track keeps its history H: the footprint (box) of its cluster at every frame it was
// seen within the last history_s. Not thread safe.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include <Eigen/Core>

#include "kestrel/perception/classification.hpp"
#include "kestrel/perception/cluster_measurement.hpp"
#include "kestrel/perception/kalman.hpp"
#include "kestrel/perception/motion_filter.hpp"
#include "kestrel/perception/types.hpp"

namespace kestrel::perception {

struct TrackerConfig {
  enum class Association { kPropagated, kPreviousFrame };
  Association association = Association::kPropagated;
  double gate_m = 0.6;            // largest centre distance of an association
  double gate_growth_mps = 1.0;   // added to a lost track's gate per second lost
  double max_speed_mps = 2.5;     // a lost track is also sought this fast from where it was last seen;
                                  // no track moves faster (the filter's velocity is capped)
  double doubt_after_lost_s = 0.2;  // found again after this long lost: its dynamic class is doubted
  double size_gate_ratio = 0.5;   // a mature track takes no cluster whose size differs by more than
  double size_gate_margin_m = 0.15;  // ratio x its own size + margin (0 ratio: no size gate)
  double lost_timeout_s = 1.0;    // t_d
  double history_s = 1.0;         // how far back a track's footprints reach
  int min_hits_for_prior = 5;     // a track seen this often, and whole (nothing cut off) at least
                                  // min_whole_views times, lends its size to a cut-off cluster
  int min_whole_views = 3;
  double motion_gate_speed_mps = 0.5;  // a lost track faster than this takes no cluster whose
                                       // points vote static (under 10 % dynamic of >= 20 voters)
  KalmanConfig kalman;
  MeasurementConfig measurement;  // to re-estimate a cut-off cluster's centre with the track's size
};

struct Track {
  std::uint32_t id = 0;
  ManoeuvreFilter filter;
  SizeFilter size;
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;
  bool lost = false;
  std::uint32_t hits = 0;          // frames with an associated cluster
  std::uint32_t whole_views = 0;   // of those, with nothing cut off (the size seen is the size)
  int cluster = -1;                // this frame's cluster index, -1 when lost
  Eigen::Vector3d last_measured = Eigen::Vector3d::Zero();
  std::uint32_t point_count = 0;   // of the last associated cluster
  std::deque<FootprintBox> history;   // oldest first
  ClassState classification;
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();  // ellipsoid x axis (world, horizontal)

  const FootprintBox* footprint_at(double stamp_s) const;  // exact stamp, or nullptr
  bool size_known(int min_hits, int min_whole_views) const {
    return hits >= static_cast<std::uint32_t>(min_hits) && whole_views >= static_cast<std::uint32_t>(min_whole_views);
  }
};

class Tracker {
 public:
  explicit Tracker(const TrackerConfig& config);  // throws std::invalid_argument

  // One frame. Afterwards tracks()[k].cluster names the cluster each track got (-1: lost),
  // and (*track_of_cluster)[c] the index into tracks() of cluster c's track.
  void update(double stamp_s, const std::vector<ClusterMeasurement>& clusters, std::vector<int>* track_of_cluster);

  std::vector<Track>& tracks() { return tracks_; }
  // Whether a cluster's size fits a mature track's (a cut-off cluster may only be smaller).
  bool size_consistent(const Track& track, const ClusterMeasurement& m) const;
  const std::vector<Track>& tracks() const { return tracks_; }
  std::uint64_t tracks_created() const { return next_id_ - 1; }

  void clear() { tracks_.clear(); }

 private:
  struct Pair {
    double distance;
    int cluster;
    int track;
  };
  // The steps of update(), in order.
  void gate_track(int k, double stamp_s, const std::vector<ClusterMeasurement>& clusters);
  void associate(double stamp_s, const std::vector<ClusterMeasurement>& clusters, std::vector<int>* track_of_cluster);
  void update_associated(double stamp_s, const std::vector<ClusterMeasurement>& clusters);
  void drop_expired(double stamp_s, std::vector<int>* track_of_cluster);
  void start_tracks(double stamp_s, const std::vector<ClusterMeasurement>& clusters, std::vector<int>* track_of_cluster);
  TrackerConfig config_;
  std::vector<Track> tracks_;
  std::vector<Pair> pairs_;
  std::uint32_t next_id_ = 1;
};

}  // namespace kestrel::perception
