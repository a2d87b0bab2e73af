// Every parameter of the perception pipeline, grouped by stage, and its loader from
// config/perception.yaml (which documents each key's meaning, unit and range; the paper's
// §V values are the defaults there). The loader reads every key strictly through
// kestrel::Config, checks ranges and cross-field rules, and fails with one line naming file
// and key.
#pragma once

#include <Eigen/Geometry>

#include "kestrel/common/config.hpp"
#include "kestrel/perception/cluster_measurement.hpp"
#include "kestrel/perception/cluster_split.hpp"
#include "kestrel/perception/dbscan.hpp"
#include "kestrel/perception/depth_projection.hpp"
#include "kestrel/perception/motion_voting.hpp"
#include "kestrel/perception/tracker.hpp"
#include "kestrel/perception/voxel_filter.hpp"

namespace kestrel::perception {

struct FrameCheckConfig {
  double max_garbage_rough_fraction = 0.5;  // a frame rougher than this is garbage
  int min_pairs_for_garbage_test = 500;     // fewer neighbour pairs: too little to judge
  double time_reset_s = 1.0;                // a stamp this far backwards resets all state
};

struct ClassifyConfig {
  bool enabled = true;               // false: every track stays unknown (the baseline)
  double reference_delay_s = 0.3;    // delta = xi
  double reference_tolerance_s = 0.05;
  int votes_abs = 100;               // l_abs
  double votes_rel = 0.8;            // l_rel
  double horizon_s = 0.3;            // t_h
  int min_voters = 10;               // fewer: the frame's vote is undecided
  bool sticky_dynamic = true;        // a track once dynamic stays dynamic
  VotingConfig voting;
};

struct OutputConfig {
  enum class Publish { kDynamic, kAll };
  Publish publish = Publish::kDynamic;  // which tracks become obstacles
  double inflation_m = 0.2;             // r
  double heading_min_speed_mps = 0.2;   // the ellipsoid turns with the velocity above this
};

struct PerceptionConfig {
  Eigen::Isometry3d T_body_camera = Eigen::Isometry3d::Identity();  // optical frame
  double pose_max_gap_s = 0.05;
  double pose_history_s = 2.0;
  FrameCheckConfig frame;
  ProjectionConfig projection;
  VoxelFilterConfig filter;
  DbscanConfig cluster;
  SplitConfig split;
  MeasurementConfig measurement;  // floor, cut and voxel size copied from the stages above
  TrackerConfig tracking;
  ClassifyConfig classify;
  OutputConfig output;
};

// Reads the whole file's schema (does not call finish(): the caller may read more keys).
PerceptionConfig load_perception_config(const kestrel::Config& config);

// The paper's comparison baseline from a configuration: every cluster an ellipsoid (all
// tracks published), no classification, association to the previous frame's clusters, the
// plain centroid as the centre.
PerceptionConfig baseline_of(const PerceptionConfig& config);

}  // namespace kestrel::perception
