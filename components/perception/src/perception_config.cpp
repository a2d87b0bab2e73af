#include "kestrel/perception/perception_config.hpp"

#include <string>

#include "kestrel/common/camera.hpp"

namespace kestrel::perception {

PerceptionConfig load_perception_config(const kestrel::Config& cfg) {
  PerceptionConfig c;
  {
    const auto t = cfg.get_doubles("camera.translation_m", 3);
    const auto rpy = cfg.get_doubles("camera.rpy_rad", 3);
    for (double a : rpy) {
      if (!(a >= -M_PI && a <= M_PI)) cfg.fail("camera.rpy_rad", "each angle must lie in [-pi, pi]");
    }
    c.T_body_camera = kestrel::camera_extrinsic(Eigen::Vector3d(t[0], t[1], t[2]), rpy[0], rpy[1], rpy[2]);
  }
  c.pose_max_gap_s = cfg.get_double("pose.max_gap_s", 1e-3, 1.0);
  c.pose_history_s = cfg.get_double("pose.history_s", 0.1, 60.0);

  c.frame.max_garbage_rough_fraction = cfg.get_double("frame.max_garbage_rough_fraction", 0.01, 1.0);
  c.frame.min_pairs_for_garbage_test = cfg.get_int("frame.min_pairs_for_garbage_test", 1);
  c.frame.time_reset_s = cfg.get_double("frame.time_reset_s", 1e-3, 3600.0);

  ProjectionConfig& p = c.projection;
  p.pixel_stride = cfg.get_int("projection.pixel_stride", 1, 16);
  p.min_depth_m = cfg.get_double("projection.min_depth_m", 0.05, 20.0);
  p.max_depth_m = cfg.get_double("projection.max_depth_m", 0.1, 65.0);
  if (!(p.max_depth_m > p.min_depth_m)) cfg.fail("projection.max_depth_m", "must exceed projection.min_depth_m");
  p.jump_min_mm = cfg.get_int("projection.jump_min_mm", 1, 10000);
  p.jump_ratio = cfg.get_double("projection.jump_ratio", 0.0, 1.0);
  p.floor_z_m = cfg.get_double("ground.floor_z_m", -100.0, 100.0);
  p.ground_cut_m = cfg.get_double("ground.cut_height_m", -1.0, 2.0);

  c.filter.voxel_size_m = cfg.get_double("filter.voxel_size_m", 0.01, 1.0);
  c.filter.min_points_per_voxel = cfg.get_int("filter.min_points_per_voxel", 1, 1000);

  c.cluster.eps_m = cfg.get_double("cluster.eps_m", 0.01, 5.0);
  if (c.cluster.eps_m < c.filter.voxel_size_m) {
    cfg.fail("cluster.eps_m", "must be at least filter.voxel_size_m, or neighbouring voxels never connect");
  }
  c.cluster.min_points = cfg.get_int("cluster.min_points", 1, 1000);
  c.split.enabled = cfg.get<bool>("cluster.split_merged");
  c.split.margin_m = cfg.get_double("cluster.split_margin_m", 0.0, 2.0);
  c.split.min_points = c.cluster.min_points;
  c.split.min_dynamic_share = cfg.get_double("cluster.split_min_dynamic_share", 0.0, 1.0);
  c.split.max_lost_s = cfg.get_double("cluster.split_max_lost_s", 0.0, 10.0);

  MeasurementConfig& m = c.measurement;
  m.method = cfg.get_choice("measurement.method", {"visibility_aware", "centroid"}) == "centroid"
                 ? MeasurementConfig::Method::kCentroid
                 : MeasurementConfig::Method::kVisibilityAware;
  m.surface_offset_ratio = cfg.get_double("measurement.surface_offset_ratio", 0.0, 1.0);
  m.occluder_margin_m = cfg.get_double("measurement.occluder_margin_m", 0.0, 5.0);
  m.reconstructed_noise_m = cfg.get_double("measurement.reconstructed_noise_m", 1e-4, 10.0);
  m.unobserved_noise_m = cfg.get_double("measurement.unobserved_noise_m", 1e-4, 100.0);
  m.floor_touch_margin_m = cfg.get_double("ground.floor_touch_margin_m", 0.0, 1.0);
  m.floor_z_m = p.floor_z_m;
  m.ground_cut_m = p.ground_cut_m;
  m.voxel_size_m = c.filter.voxel_size_m;

  TrackerConfig& t = c.tracking;
  const std::string association = cfg.get_choice("tracking.association", {"propagated", "previous_frame"});
  t.association = association == "propagated" ? TrackerConfig::Association::kPropagated
                                              : TrackerConfig::Association::kPreviousFrame;
  t.gate_m = cfg.get_double("tracking.gate_m", 0.01, 10.0);
  t.gate_growth_mps = cfg.get_double("tracking.gate_growth_mps", 0.0, 10.0);
  t.max_speed_mps = cfg.get_double("tracking.max_speed_mps", 0.0, 50.0);
  t.doubt_after_lost_s = cfg.get_double("tracking.doubt_after_lost_s", 0.0, 10.0);
  t.size_gate_ratio = cfg.get_double("tracking.size_gate_ratio", 0.0, 10.0);
  t.size_gate_margin_m = cfg.get_double("tracking.size_gate_margin_m", 0.0, 5.0);
  t.lost_timeout_s = cfg.get_double("tracking.lost_timeout_s", 0.0, 10.0);
  t.history_s = cfg.get_double("tracking.history_s", 0.0, 10.0);
  t.kalman.accel_noise_mps2 = cfg.get_double("tracking.accel_noise_mps2", 1e-3, 100.0);
  t.kalman.vertical_accel_noise_mps2 = cfg.get_double("tracking.vertical_accel_noise_mps2", 1e-3, 100.0);
  t.kalman.measurement_noise_m = cfg.get_double("tracking.measurement_noise_m", 1e-4, 10.0);
  t.min_hits_for_prior = cfg.get_int("tracking.min_hits_for_prior", 1, 1000);
  t.min_whole_views = cfg.get_int("tracking.min_whole_views", 0, 1000);
  t.motion_gate_speed_mps = cfg.get_double("tracking.motion_gate_speed_mps", 0.0, 50.0);
  t.kalman.manoeuvre_accel_mps2 = cfg.get_double("tracking.manoeuvre_accel_mps2", 0.0, 1000.0);
  t.kalman.manoeuvre_rate_per_s = cfg.get_double("tracking.manoeuvre_rate_per_s", 0.0, 100.0);
  t.kalman.manoeuvre_end_rate_per_s = cfg.get_double("tracking.manoeuvre_end_rate_per_s", 0.0, 100.0);
  t.kalman.initial_velocity_sigma_mps = cfg.get_double("tracking.initial_velocity_sigma_mps", 1e-3, 100.0);
  t.kalman.size_noise_m_per_sqrt_s = cfg.get_double("tracking.size_noise_m_per_sqrt_s", 0.0, 10.0);
  t.kalman.size_measurement_noise_m = cfg.get_double("tracking.size_measurement_noise_m", 1e-4, 10.0);

  m.noise_m = t.kalman.measurement_noise_m;
  t.measurement = m;

  ClassifyConfig& k = c.classify;
  k.enabled = cfg.get<bool>("classify.enabled");
  k.reference_delay_s = cfg.get_double("classify.reference_delay_s", 0.01, 5.0);
  k.reference_tolerance_s = cfg.get_double("classify.reference_tolerance_s", 0.0, 5.0);
  if (!(k.reference_tolerance_s < k.reference_delay_s)) {
    cfg.fail("classify.reference_tolerance_s", "must be smaller than classify.reference_delay_s");
  }
  k.votes_abs = cfg.get_int("classify.votes_abs", 1);
  k.votes_rel = cfg.get_double("classify.votes_rel", 0.0, 1.0);
  k.horizon_s = cfg.get_double("classify.horizon_s", 0.0, 10.0);
  k.min_voters = cfg.get_int("classify.min_voters", 1);
  k.sticky_dynamic = cfg.get<bool>("classify.sticky_dynamic");
  VotingConfig& v = k.voting;
  v.dynamic_speed_mps = cfg.get_double("classify.dynamic_speed_mps", 1e-3, 10.0);
  v.occlusion_margin_m = cfg.get_double("classify.occlusion_margin_m", 0.0, 5.0);
  v.self_footprint_margin_m = cfg.get_double("classify.self_footprint_margin_m", 0.0, 2.0);
  v.reference_stride = cfg.get_int("classify.reference_stride", 1, 16);
  v.index = cfg.get_choice("classify.index", {"image", "kdtree"}) == "image" ? VotingConfig::Index::kImage
                                                                            : VotingConfig::Index::kKdTree;
  v.min_depth_m = p.min_depth_m;
  v.max_depth_m = cfg.get_double("classify.reference_max_depth_m", 0.1, 65.0);
  if (v.max_depth_m < p.max_depth_m) {
    cfg.fail("classify.reference_max_depth_m", "must be at least projection.max_depth_m");
  }

  c.output.publish = cfg.get_choice("output.publish", {"dynamic", "all"}) == "dynamic"
                         ? OutputConfig::Publish::kDynamic
                         : OutputConfig::Publish::kAll;
  c.output.inflation_m = cfg.get_double("output.inflation_m", 0.0, 5.0);
  c.output.heading_min_speed_mps = cfg.get_double("output.heading_min_speed_mps", 0.0, 10.0);
  return c;
}

PerceptionConfig baseline_of(const PerceptionConfig& config) {
  PerceptionConfig b = config;
  b.tracking.association = TrackerConfig::Association::kPreviousFrame;
  b.classify.enabled = false;
  b.split.enabled = false;
  b.output.publish = OutputConfig::Publish::kAll;
  b.measurement.method = MeasurementConfig::Method::kCentroid;
  b.tracking.measurement = b.measurement;
  return b;
}

}  // namespace kestrel::perception
