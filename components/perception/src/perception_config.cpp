#include "kestrel/perception/perception_config.hpp"

#include <string>

#include "kestrel/common/camera.hpp"
#include "kestrel/common/parameters.hpp"

namespace kestrel::perception {

Eigen::Isometry3d camera_mounting(const std::vector<double>& t, const std::vector<double>& rpy) {
  return camera_extrinsic(Eigen::Vector3d(t[0], t[1], t[2]), rpy[0], rpy[1], rpy[2]);
}

// One entry per key, in the file's order: a table (what each key means and where it goes), so it
// stays one function however long the table grows.
void declare_parameters(ParameterDeclarations& d, PerceptionConfig& c) {
  d.title("kestrel-perception: occlusion-aware dynamic perception (paper §III).",
          {"Units: metres, seconds, m/s, radians; depth images are millimetres. Defaults are the paper's §V",
           "values where it gives them (xi = delta = 0.3 s, v_d = 0.2 m/s, t_h = 0.3 s); the rest were tuned on",
           "the paper_table1 scenario (components/perception/README.md, \"Table I\")."});

  d.section("camera", "mounting of the depth camera on the vehicle: body frame FLU -> camera optical frame");
  d.numbers("camera.translation_m", &c.camera_translation_m, 3, {}, "m", "optical centre in the body frame");
  d.numbers("camera.rpy_rad", &c.camera_rpy_rad, 3, {-M_PI, M_PI}, "rad",
            "roll, pitch, yaw of the camera's forward axis from the body's; +pitch looks down");
  d.derive([&c] { c.T_body_camera = camera_mounting(c.camera_translation_m, c.camera_rpy_rad); });

  d.section("pose", "");
  d.number("pose.max_gap_s", &c.pose_max_gap_s, {1e-3, 1.0}, "s",
           "widest odometry bracket a frame's pose may be interpolated across; wider -> frame dropped (pose_gap). "
           "kestrel-perception also waits at most this long for the odometry sample after a frame's stamp");
  d.number("pose.history_s", &c.pose_history_s, {0.1, 60.0}, "s", "odometry kept for lookups");

  FrameCheckConfig& f = c.frame;
  d.section("frame", "");
  d.number("frame.max_garbage_rough_fraction", &f.max_garbage_rough_fraction, {0.01, 1.0}, "",
           "a frame whose neighbouring samples jump (see projection.jump_*) more often than this is garbage and dropped");
  d.integer("frame.min_pairs_for_garbage_test", &f.min_pairs_for_garbage_test, {1}, "",
            "fewer neighbouring sample pairs with returns than this: too little to judge, not tested");
  d.number("frame.time_reset_s", &f.time_reset_s, {1e-3, 3600.0}, "s",
           "a frame or odometry stamp this far backwards (restarted sim/replay) resets tracks, references and "
           "odometry; smaller steps back are dropped");

  ProjectionConfig& p = c.projection;
  d.section("projection", "");
  d.integer("projection.pixel_stride", &p.pixel_stride, {1, 16}, "",
            "back-project every n-th pixel in u and v (2 -> 424 x 240 samples of an 848 x 480 image)");
  d.number("projection.min_depth_m", &p.min_depth_m, {0.05, 20.0}, "m",
           "nearer returns are ignored (the D455 minimum is about 0.4 m at 848 x 480)");
  d.number("projection.max_depth_m", &p.max_depth_m, {0.1, 65.0}, "m",
           "farther returns are ignored (depth noise grows with the square of depth)");
  d.rule("projection.max_depth_m", [&p] { return p.max_depth_m > p.min_depth_m; }, "must exceed projection.min_depth_m");
  d.integer("projection.jump_min_mm", &p.jump_min_mm, {1, 10000}, "mm",
            "neighbouring samples \"jump\" when their depths differ by more than max(this, jump_ratio * depth)");
  d.number("projection.jump_ratio", &p.jump_ratio, {0.0, 1.0}, "", "see projection.jump_min_mm");

  MeasurementConfig& m = c.measurement;
  d.section("ground", "");
  d.number("ground.floor_z_m", &p.floor_z_m, {-100.0, 100.0}, "m", "world height of the floor");
  d.number("ground.cut_height_m", &p.ground_cut_m, {-1.0, 2.0}, "m",
           "points lower than floor_z_m + this are ground: neither clustered, voted nor sent to the map");
  d.number("ground.floor_touch_margin_m", &m.floor_touch_margin_m, {0.0, 1.0}, "m",
           "a cluster reaching down to within this of the cut stands on the floor (its extent goes down to floor_z_m)");

  d.section("filter", "");
  d.number("filter.voxel_size_m", &c.filter.voxel_size_m, {0.01, 1.0}, "m",
           "voxel grid edge; each voxel becomes one point, the mean of its points");
  d.integer("filter.min_points_per_voxel", &c.filter.min_points_per_voxel, {1, 1000}, "",
            "voxels with fewer points are speckle and dropped");

  SplitConfig& split = c.split;
  d.section("cluster", "");
  d.number("cluster.eps_m", &c.cluster.eps_m, {0.01, 5.0}, "m", "DBSCAN neighbourhood radius");
  d.rule("cluster.eps_m", [&c] { return c.cluster.eps_m >= c.filter.voxel_size_m; },
         "must be at least filter.voxel_size_m, or neighbouring voxels never connect");
  d.integer("cluster.min_points", &c.cluster.min_points, {1, 1000}, "",
            "DBSCAN core-point threshold (itself included); non-core points far from any core point are noise, dropped");
  d.flag("cluster.split_merged", &split.enabled,
         "a dynamic track splits its predicted body out of a cluster it merged into (a walker touching a box)");
  d.number("cluster.split_margin_m", &split.margin_m, {0.0, 2.0}, "m",
           "added to the body's radius and half height when claiming points");
  d.number("cluster.split_min_dynamic_share", &split.min_dynamic_share, {0.0, 1.0}, "",
           "only a claimed part with this share of its voters voting dynamic is split off (a prediction resting on a "
           "pillar carves nothing out of it)");
  d.number("cluster.split_max_lost_s", &split.max_lost_s, {0.0, 10.0}, "s",
           "a track lost up to this long still claims its body (the merge is what lost it)");

  d.section("measurement", "");
  d.choice("measurement.method", &m.method,
           {{"visibility_aware", MeasurementConfig::Method::kVisibilityAware},
            {"centroid", MeasurementConfig::Method::kCentroid}},
           "visibility_aware: the centre corrected for the unseen back, the cut-off feet and cut-off sides; "
           "centroid: the plain mean of the points, as the baseline");
  d.number("measurement.surface_offset_ratio", &m.surface_offset_ratio, {0.0, 1.0}, "",
           "the centre lies this many lateral half-widths behind the centroid along the view ray (pi/4: the visible "
           "half of a round body)");
  d.number("measurement.occluder_margin_m", &m.occluder_margin_m, {0.0, 5.0}, "m",
           "a surface this much nearer just beyond a cluster's silhouette hides that side of it");
  d.number("measurement.reconstructed_noise_m", &m.reconstructed_noise_m, {1e-4, 10.0}, "m",
           "sigma of a centre coordinate placed from a free edge and the track's size");
  d.number("measurement.unobserved_noise_m", &m.unobserved_noise_m, {1e-4, 100.0}, "m",
           "sigma of a centre coordinate with no free edge (the filter coasts there)");

  TrackerConfig& t = c.tracking;
  KalmanConfig& k = t.kalman;
  d.section("tracking", "");
  d.choice("tracking.association", &t.association,
           {{"propagated", TrackerConfig::Association::kPropagated},
            {"previous_frame", TrackerConfig::Association::kPreviousFrame}},
           "propagated (paper: to the KF-propagated centres); previous_frame (the baseline: to the previous frame's "
           "clusters, no lost tracks)");
  d.number("tracking.gate_m", &t.gate_m, {0.01, 10.0}, "m",
           "largest distance between a cluster's centre and a track's propagated centre to associate them");
  d.number("tracking.gate_growth_mps", &t.gate_growth_mps, {0.0, 10.0}, "m/s",
           "a lost track's gate around its prediction grows by this per second lost");
  d.number("tracking.max_speed_mps", &t.max_speed_mps, {0.0, 50.0}, "m/s",
           "a lost track may also be re-acquired this fast from where it was last seen (it turned while hidden); no "
           "track is faster (its velocity is capped)");
  d.number("tracking.doubt_after_lost_s", &t.doubt_after_lost_s, {0.0, 10.0}, "s",
           "a track found again after being lost this long must earn its dynamic class again (it may have been found "
           "on something else)");
  d.number("tracking.size_gate_ratio", &t.size_gate_ratio, {0.0, 10.0}, "",
           "a track whose size is known takes no cluster whose radius or half height differs from its own by more "
           "than this share + size_gate_margin_m (a cut-off cluster may be smaller); 0: no size gate");
  d.number("tracking.size_gate_margin_m", &t.size_gate_margin_m, {0.0, 5.0}, "m", "see tracking.size_gate_ratio");
  d.number("tracking.lost_timeout_s", &t.lost_timeout_s, {0.0, 10.0}, "s", "t_d, a track unseen for longer is dropped");
  d.number("tracking.history_s", &t.history_s, {0.0, 10.0}, "s",
           "footprints kept in a track's history H (the map Re-Frees them once it is dynamic)");
  d.number("tracking.accel_noise_mps2", &k.accel_noise_mps2, {1e-3, 100.0}, "m/s^2",
           "horizontal white-noise acceleration of the conservative constant-velocity model");
  d.number("tracking.vertical_accel_noise_mps2", &k.vertical_accel_noise_mps2, {1e-3, 100.0}, "m/s^2",
           "the same vertically (what walks stays on the floor)");
  d.number("tracking.measurement_noise_m", &k.measurement_noise_m, {1e-4, 10.0}, "m",
           "sigma of a measured centre seen whole, per axis");
  d.integer("tracking.min_hits_for_prior", &t.min_hits_for_prior, {1, 1000}, "", "a track seen this many times ...");
  d.integer("tracking.min_whole_views", &t.min_whole_views, {0, 1000}, "",
            "... and this many times whole (nothing cut off) knows its size: it lends it to a cluster cut off by the "
            "border or an occluder, and takes no cluster of another size");
  d.number("tracking.motion_gate_speed_mps", &t.motion_gate_speed_mps, {0.0, 50.0}, "m/s",
           "a lost track faster than this is not found again on a cluster whose points vote static (under 10 % of at "
           "least 20 voters); 0: off");
  d.number("tracking.initial_velocity_sigma_mps", &k.initial_velocity_sigma_mps, {1e-3, 100.0}, "m/s",
           "sigma of a new track's (zero) velocity");
  d.number("tracking.manoeuvre_accel_mps2", &k.manoeuvre_accel_mps2, {0.0, 1000.0}, "m/s^2",
           "horizontal white acceleration of the second, manoeuvre model of the IMM (turns, stops, bounces); 0: the "
           "conservative model alone");
  d.number("tracking.manoeuvre_rate_per_s", &k.manoeuvre_rate_per_s, {0.0, 100.0}, "1/s",
           "rate of switching into the manoeuvre model");
  d.number("tracking.manoeuvre_end_rate_per_s", &k.manoeuvre_end_rate_per_s, {0.0, 100.0}, "1/s",
           "rate of switching back");
  d.number("tracking.size_noise_m_per_sqrt_s", &k.size_noise_m_per_sqrt_s, {0.0, 10.0}, "m/sqrt(s)",
           "random walk of the size (radius, half height)");
  d.number("tracking.size_measurement_noise_m", &k.size_measurement_noise_m, {1e-4, 10.0}, "m",
           "sigma of a measured size");

  ClassifyConfig& cl = c.classify;
  VotingConfig& v = cl.voting;
  d.section("classify", "");
  d.flag("classify.enabled", &cl.enabled, "false: no classification, every track stays unknown (the baseline)");
  d.number("classify.reference_delay_s", &cl.reference_delay_s, {0.01, 5.0}, "s",
           "delta (= xi), age of the reference frame voted against");
  d.number("classify.reference_tolerance_s", &cl.reference_tolerance_s, {0.0, 5.0}, "s",
           "the nearest buffered frame to t - delta must be this close, else no vote this frame");
  d.rule("classify.reference_tolerance_s", [&cl] { return cl.reference_tolerance_s < cl.reference_delay_s; },
         "must be smaller than classify.reference_delay_s");
  d.number("classify.dynamic_speed_mps", &v.dynamic_speed_mps, {1e-3, 10.0}, "m/s",
           "v_d, a point whose nearest reference point is farther than v_d * delta votes dynamic");
  d.integer("classify.votes_abs", &cl.votes_abs, {1}, "",
            "l_abs, a cluster with at least this many dynamic votes is dynamic (paper: 100; here a vote is a 0.1 m "
            "voxel, a whole walker casts ~200, and 100 let a walker merged with a pillar make the pillar dynamic)");
  d.number("classify.votes_rel", &cl.votes_rel, {0.0, 1.0}, "",
           "l_rel, or with at least this share of its voters voting dynamic (paper: 0.8; a walker moving sideways at "
           "1 m/s overlaps its old surface over ~30 % of its width, whose points vote static; static clusters stay "
           "below 5 %)");
  d.number("classify.horizon_s", &cl.horizon_s, {0.0, 10.0}, "s",
           "t_h, a class is final only after every vote over this long agreed");
  d.integer("classify.min_voters", &cl.min_voters, {1}, "", "fewer points able to vote: this frame's vote is undecided");
  d.flag("classify.sticky_dynamic", &cl.sticky_dynamic,
         "a track once final dynamic stays dynamic (a person who stops will walk on); false: the paper's rule, static "
         "again after t_h of static votes");
  d.number("classify.occlusion_margin_m", &v.occlusion_margin_m, {0.0, 5.0}, "m",
           "epsilon, a point this far behind the reference depth at its pixel was occluded and does not vote");
  d.number("classify.self_footprint_margin_m", &v.self_footprint_margin_m, {0.0, 2.0}, "m",
           "an occluder inside the track's own footprint at t - delta (grown by this) is self-occlusion: the point "
           "still votes");
  d.integer("classify.reference_stride", &v.reference_stride, {1, 16}, "",
            "the dense reference cloud takes every n-th pixel of the reference image");
  d.number("classify.reference_max_depth_m", &v.max_depth_m, {0.1, 65.0}, "m",
           "depth range of the reference cloud; beyond max_depth_m so an obstacle approached at speed was still in "
           "range delta ago");
  d.rule("classify.reference_max_depth_m", [&] { return v.max_depth_m >= p.max_depth_m; },
         "must be at least projection.max_depth_m");
  d.choice("classify.index", &v.index,
           {{"image", VotingConfig::Index::kImage}, {"kdtree", VotingConfig::Index::kKdTree}},
           "image: the depth image as the spatial index; kdtree: the paper's kd-tree over the reference cloud (same "
           "votes, slower)");

  d.section("output", "");
  d.choice("output.publish", &c.output.publish,
           {{"dynamic", OutputConfig::Publish::kDynamic}, {"all", OutputConfig::Publish::kAll}},
           "dynamic (paper: dynamic tracks become ellipsoids); all (every track, the baseline)");
  d.number("output.inflation_m", &c.output.inflation_m, {0.0, 5.0}, "m", "r, added to every semi-axis");
  d.number("output.heading_min_speed_mps", &c.output.heading_min_speed_mps, {0.0, 10.0}, "m/s",
           "the ellipsoid's x axis follows the horizontal velocity above this speed");

  // The stages share what they must agree on: the floor and cut, the voxel size, the noise of a
  // centre seen whole, the clusters' minimum size and the projection's near limit.
  d.derive([&c] {
    MeasurementConfig& m = c.measurement;
    m.floor_z_m = c.projection.floor_z_m;
    m.ground_cut_m = c.projection.ground_cut_m;
    m.voxel_size_m = c.filter.voxel_size_m;
    m.noise_m = c.tracking.kalman.measurement_noise_m;
    c.tracking.measurement = m;
    c.split.min_points = c.cluster.min_points;
    c.classify.voting.min_depth_m = c.projection.min_depth_m;
  });
}

PerceptionConfig load_perception_config(const kestrel::Config& cfg) {
  return load_declared<PerceptionConfig>(cfg, declare_parameters);
}

PerceptionConfig default_perception_config() { return declared_defaults<PerceptionConfig>("perception", declare_parameters); }

ParameterDocs perception_parameter_docs() { return declared_docs<PerceptionConfig>("perception", declare_parameters); }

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
