// Every parameter of the perception pipeline, grouped by stage. Each key of
// config/perception.yaml is declared once (declare_parameters, perception_config.cpp) with its
// unit, range and meaning; its default is the field's initializer in these structs (the paper's
// §V values where it gives them). The loader reads every key strictly through kestrel::Config,
// checks ranges and cross-field rules, and fails with one line naming file and key; the shipped
// file and the README's table are rendered from the same declarations.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
#include "kestrel/perception/cluster_measurement.hpp"
#include "kestrel/perception/cluster_split.hpp"
#include "kestrel/perception/dbscan.hpp"
#include "kestrel/perception/depth_projection.hpp"
#include "kestrel/perception/motion_voting.hpp"
#include "kestrel/perception/tracker.hpp"
#include "kestrel/perception/voxel_filter.hpp"

namespace kestrel::perception {

// Body FLU <- camera optical frame for a camera at translation_m (3 numbers) with roll, pitch,
// yaw rpy_rad (3 numbers) of its forward axis from the body's (common/camera.hpp).
Eigen::Isometry3d camera_mounting(const std::vector<double>& translation_m, const std::vector<double>& rpy_rad);

struct FrameCheckConfig {
  double max_garbage_rough_fraction = 0.5;  // a frame rougher than this is garbage
  int min_pairs_for_garbage_test = 500;     // fewer neighbour pairs: too little to judge
  double time_reset_s = 1.0;                // a stamp this far backwards resets all state
};

struct ClassifyConfig {
  bool enabled = true;               // false: every track stays unknown (the baseline)
  double reference_delay_s = 0.3;    // delta = xi
  double reference_tolerance_s = 0.05;
  int votes_abs = 300;               // l_abs (paper: 100)
  double votes_rel = 0.5;            // l_rel (paper: 0.8)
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
  // The camera's mounting: its optical centre in the body frame (FLU), m, and the roll, pitch and
  // yaw of its forward axis from the body's, rad.
  std::vector<double> camera_translation_m = {0.1, 0.0, 0.0};
  std::vector<double> camera_rpy_rad = {0.0, 0.0, 0.0};
  // Body FLU <- camera optical frame: computed from the two above (here and when loading); a
  // caller that knows the mounting as a transform (the simulator's camera) may set it directly.
  Eigen::Isometry3d T_body_camera = camera_mounting(camera_translation_m, camera_rpy_rad);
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

// Every key of config/perception.yaml, bound to the fields of `c` (parameters.hpp).
void declare_parameters(ParameterDeclarations& d, PerceptionConfig& c);
// Reads the whole file's schema (does not call Config::finish(): the caller may read more keys).
PerceptionConfig load_perception_config(const kestrel::Config& config);
// The declared defaults, with the values derived from them (what config/perception.yaml ships).
PerceptionConfig default_perception_config();
// The declarations, for the shipped file and the README (kestrel-perception --print-params).
ParameterDocs perception_parameter_docs();

// The paper's comparison baseline from a configuration: every cluster an ellipsoid (all
// tracks published), no classification, association to the previous frame's clusters, the
// plain centroid as the centre.
PerceptionConfig baseline_of(const PerceptionConfig& config);

}  // namespace kestrel::perception
