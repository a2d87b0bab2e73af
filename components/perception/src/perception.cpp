#include "kestrel/common/clock.hpp"
#include "kestrel/perception/perception.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "kestrel/perception/cluster_measurement.hpp"
#include "kestrel/perception/cluster_split.hpp"
#include "kestrel/perception/depth_projection.hpp"

namespace kestrel::perception {
namespace {

// Wall and CPU time together: on a shared machine the wall clock also counts time the thread
// spent waiting for a core.
struct Stamp {
  SteadyClock::time_point wall;
  double cpu_ms;
  static Stamp now() { return {SteadyClock::now(), thread_cpu_ms()}; }
};

// The stage times of one frame from its stamps (t2 to t2b is the voting, part of classify).
void record_stage_times(const Stamp& t0, const Stamp& t1, const Stamp& t2, const Stamp& t2b, const Stamp& t3,
                        const Stamp& t4, const Stamp& t5, const Stamp& t6, PerceptionHealth* health) {
  StageTimes& s = health->last;
  s.project_ms = ms_between(t0.wall, t1.wall);
  s.filter_ms = ms_between(t1.wall, t2.wall);
  s.cluster_ms = ms_between(t2b.wall, t3.wall);
  s.track_ms = ms_between(t3.wall, t4.wall);
  s.classify_ms = ms_between(t2.wall, t2b.wall) + ms_between(t4.wall, t5.wall);
  s.output_ms = ms_between(t5.wall, t6.wall);
  s.total_ms = ms_between(t0.wall, t6.wall);
  StageTimes& c = health->last_cpu;
  c.project_ms = t1.cpu_ms - t0.cpu_ms;
  c.filter_ms = t2.cpu_ms - t1.cpu_ms;
  c.cluster_ms = t3.cpu_ms - t2b.cpu_ms;
  c.track_ms = t4.cpu_ms - t3.cpu_ms;
  c.classify_ms = (t2b.cpu_ms - t2.cpu_ms) + (t5.cpu_ms - t4.cpu_ms);
  c.output_ms = t6.cpu_ms - t5.cpu_ms;
  c.total_ms = t6.cpu_ms - t0.cpu_ms;
  health->project.add(s.project_ms);
  health->filter.add(s.filter_ms);
  health->cluster.add(s.cluster_ms);
  health->track.add(s.track_ms);
  health->classify.add(s.classify_ms);
  health->output.add(s.output_ms);
  health->total.add(s.total_ms);
}

bool camera_ok(const PinholeCamera& c) {
  return c.width > 0 && c.height > 0 && c.width <= 16384 && c.height <= 16384 && std::isfinite(c.fx) &&
         std::isfinite(c.fy) && std::isfinite(c.cx) && std::isfinite(c.cy) && c.fx > 0.0 && c.fy > 0.0;
}

}  // namespace

Perception::Perception(const PerceptionConfig& config)
    : config_(config),
      poses_(config.pose_max_gap_s, config.pose_history_s),
      voxel_filter_(config.filter),
      dbscan_(config.cluster),
      tracker_(config.tracking),
      voter_(config.classify.voting) {}

void Perception::add_odometry(const StampedPose& pose) {
  PoseBuffer::Insert r = poses_.add(pose);
  if (r == PoseBuffer::Insert::kNotIncreasing && poses_.newest_stamp() - pose.stamp_s > config_.frame.time_reset_s) {
    poses_.clear();  // the clock restarted (simulator or replay): the old odometry is of another run
    ++health_.odometry_resets;
    r = poses_.add(pose);
  }
  switch (r) {
    case PoseBuffer::Insert::kOk: ++health_.odometry_accepted; break;
    case PoseBuffer::Insert::kNotIncreasing: ++health_.odometry_not_increasing; break;
    case PoseBuffer::Insert::kInvalid: ++health_.odometry_invalid; break;
  }
}

void Perception::reset() {
  tracker_.clear();
  poses_.clear();
  for (auto& r : references_) spare_references_.push_back(std::move(r));
  references_.clear();
  have_stamp_ = false;
}

FrameStatus Perception::check(const DepthImageView& depth, const PinholeCamera& camera) {
  if (!camera_ok(camera)) return FrameStatus::kBadCameraInfo;
  if (depth.data == nullptr || depth.width != camera.width || depth.height != camera.height ||
      depth.step_bytes < 2 * static_cast<std::size_t>(depth.width) ||
      depth.size_bytes < depth.step_bytes * (static_cast<std::size_t>(depth.height) - 1) + 2 * depth.width) {
    return FrameStatus::kImageSizeMismatch;
  }
  if (!std::isfinite(depth.stamp_s)) return FrameStatus::kStampNotIncreasing;
  if (have_stamp_ && !(depth.stamp_s > last_stamp_s_)) {
    if (last_stamp_s_ - depth.stamp_s <= config_.frame.time_reset_s) return FrameStatus::kStampNotIncreasing;
    // A clock restarted: what we track belongs to another run. Odometry resets itself.
    tracker_.clear();
    for (auto& r : references_) spare_references_.push_back(std::move(r));
    references_.clear();
    have_stamp_ = false;
    ++health_.time_resets;
  }
  Eigen::Isometry3d T_world_body;
  switch (poses_.lookup(depth.stamp_s, &T_world_body)) {
    case PoseBuffer::Lookup::kOk: break;
    case PoseBuffer::Lookup::kEmpty: return FrameStatus::kNoOdometry;
    case PoseBuffer::Lookup::kTooOld: return FrameStatus::kPoseTooOld;
    case PoseBuffer::Lookup::kTooNew: return FrameStatus::kPoseTooNew;
    case PoseBuffer::Lookup::kGap: return FrameStatus::kPoseGap;
  }
  T_world_camera_ = T_world_body * config_.T_body_camera;
  return FrameStatus::kOk;
}

FrameStatus Perception::process(const DepthImageView& depth, const PinholeCamera& camera) {
  const Stamp t0 = Stamp::now();
  ++health_.frames_received;
  const FrameStatus status = project_frame(depth, camera);
  if (status != FrameStatus::kOk) {
    ++health_.dropped[static_cast<int>(status)];
    return status;
  }
  const double stamp = depth.stamp_s;
  keep_reference(depth, camera);
  const Stamp t1 = Stamp::now();

  voxel_filter_.filter(raw_points_, &voxels_, &voxel_counts_, &voxel_z_);
  const Stamp t2 = Stamp::now();

  vote_points(stamp);
  const Stamp t2b = Stamp::now();

  form_clusters(stamp);
  measure_clusters(depth, camera, stamp);
  const Stamp t3 = Stamp::now();

  tracker_.update(stamp, measurements_, &track_of_cluster_);
  const int n_clusters = static_cast<int>(clusters_.size());
  for (int c = 0; c < n_clusters; ++c) clusters_[c].track_id = tracker_.tracks()[track_of_cluster_[c]].id;
  health_.tracks_created = tracker_.tracks_created();
  const Stamp t4 = Stamp::now();

  if (config_.classify.enabled) classify(stamp);
  const Stamp t5 = Stamp::now();

  build_outputs(stamp);
  const Stamp t6 = Stamp::now();

  have_stamp_ = true;
  last_stamp_s_ = stamp;
  ++frame_index_;
  ++health_.frames_processed;
  record_stage_times(t0, t1, t2, t2b, t3, t4, t5, t6, &health_);
  return FrameStatus::kOk;
}

// The frame's checks, then its projection into raw_points_: kOk, or why the frame is dropped
// (no return at all, or a rough surface that is sensor garbage).
FrameStatus Perception::project_frame(const DepthImageView& depth, const PinholeCamera& camera) {
  const FrameStatus status = check(depth, camera);
  if (status != FrameStatus::kOk) return status;
  const ProjectionStats projection = project_depth(depth, camera, T_world_camera_, config_.projection, &raw_points_);
  if (projection.no_return == projection.sampled) return FrameStatus::kNoDepth;
  if (projection.neighbour_pairs >= static_cast<std::size_t>(config_.frame.min_pairs_for_garbage_test) &&
      projection.rough_fraction() > config_.frame.max_garbage_rough_fraction) {
    return FrameStatus::kGarbageDepth;
  }
  return FrameStatus::kOk;
}

// Every filtered point votes once against the frame delta earlier (paper §III-B); clusters
// tally their points' votes after tracking.
void Perception::vote_points(double stamp) {
  reference_ = config_.classify.enabled ? find_reference(stamp) : nullptr;
  if (reference_ != nullptr) {
    voter_.set_reference(reference_);
    voter_.vote_points(voxels_, stamp - reference_->stamp_s, &point_votes_, &occluders_);
  } else {
    point_votes_.assign(voxels_.size(), PointVote::kOutside);
    if (config_.classify.enabled) ++health_.frames_without_reference;
  }
}

// DBSCAN's clusters of the filtered points, with dynamic tracks seen last frame claiming their
// bodies out of merged ones, into clusters_ (members only; measured next).
void Perception::form_clusters(double stamp) {
  const int n_found = dbscan_.cluster(voxels_, &labels_);
  member_lists_.resize(n_found);
  for (auto& m : member_lists_) m.clear();
  for (std::uint32_t i = 0; i < labels_.size(); ++i) {
    if (labels_[i] >= 0) member_lists_[labels_[i]].push_back(i);
  }
  bodies_.clear();
  for (const Track& t : tracker_.tracks()) {
    // Lost tracks too, for a while: the merge itself is what lost them (a merged cluster fits
    // no walker's size); the moving check keeps a coasting prediction from carving a wall.
    if (stamp - t.last_seen_s > config_.split.max_lost_s || t.classification.current() != PointClass::kDynamic ||
        !t.size_known(config_.tracking.min_hits_for_prior, config_.tracking.min_whole_views)) {
      continue;
    }
    bodies_.push_back({t.filter.position_at(stamp), t.size.size().x(), t.size.size().y()});
  }
  if (reference_ != nullptr) {
    health_.clusters_split += split_merged_clusters(voxels_, point_votes_, bodies_, config_.split, &member_lists_);
  }
  const int n_clusters = static_cast<int>(member_lists_.size());
  clusters_.resize(n_clusters);
  for (int c = 0; c < n_clusters; ++c) {
    clusters_[c].members.swap(member_lists_[c]);
    clusters_[c].votes = VoteResult{};
    clusters_[c].vote = PointClass::kUnknown;
  }
}

// Each cluster's measurement (centre, size, footprint; silhouette checks against the depth image)
// with its points' static and dynamic votes tallied, into measurements_ and clusters_.
void Perception::measure_clusters(const DepthImageView& depth, const PinholeCamera& camera, double stamp) {
  const int n_clusters = static_cast<int>(clusters_.size());
  measurements_.resize(n_clusters);
  const Eigen::Vector3d origin = T_world_camera_.translation();
  ViewContext view;
  view.depth = &depth;
  view.camera = &camera;
  view.T_camera_world = T_world_camera_.inverse();
  for (int c = 0; c < n_clusters; ++c) {
    measurements_[c] = measure_cluster(voxels_, voxel_counts_, voxel_z_, clusters_[c].members, origin, stamp,
                                       config_.measurement, &view);
    for (std::uint32_t i : clusters_[c].members) {
      measurements_[c].voters += point_votes_[i] == PointVote::kStatic || point_votes_[i] == PointVote::kDynamic;
      measurements_[c].dynamic_votes += point_votes_[i] == PointVote::kDynamic;
    }
    clusters_[c].measurement = measurements_[c];
  }
}

void Perception::keep_reference(const DepthImageView& depth, const PinholeCamera& camera) {
  // Only frames up to delay + tolerance old can be a reference; recycle older buffers.
  const double keep_s = config_.classify.reference_delay_s + config_.classify.reference_tolerance_s + 0.05;
  while (!references_.empty() && references_.front()->stamp_s < depth.stamp_s - keep_s) {
    spare_references_.push_back(std::move(references_.front()));
    references_.pop_front();
  }
  if (!config_.classify.enabled) return;
  std::unique_ptr<ReferenceFrame> ref;
  if (!spare_references_.empty()) {
    ref = std::move(spare_references_.back());
    spare_references_.pop_back();
  } else {
    ref = std::make_unique<ReferenceFrame>();
  }
  ref->stamp_s = depth.stamp_s;
  ref->T_world_camera = T_world_camera_;
  ref->camera = camera;
  ref->depth_mm.resize(static_cast<std::size_t>(depth.width) * depth.height);
  for (int v = 0; v < depth.height; ++v) {
    std::memcpy(ref->depth_mm.data() + static_cast<std::size_t>(v) * depth.width,
                reinterpret_cast<const std::uint8_t*>(depth.data) + static_cast<std::size_t>(v) * depth.step_bytes,
                2 * static_cast<std::size_t>(depth.width));
  }
  references_.push_back(std::move(ref));
}

const ReferenceFrame* Perception::find_reference(double stamp) const {
  const double wanted = stamp - config_.classify.reference_delay_s;
  const ReferenceFrame* best = nullptr;
  double best_error = config_.classify.reference_tolerance_s;
  for (const auto& r : references_) {
    const double error = std::abs(r->stamp_s - wanted);
    if (error <= best_error && r->stamp_s < stamp) {
      best = r.get();
      best_error = error;
    }
  }
  return best;
}

void Perception::classify(double stamp) {
  const ReferenceFrame* ref = reference_;
  if (ref == nullptr) return;
  const ClassifyConfig& k = config_.classify;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    Track& track = tracker_.tracks()[track_of_cluster_[c]];
    ClusterInfo& info = clusters_[c];
    info.votes = voter_.tally(voxels_, info.members, point_votes_, occluders_, stamp - ref->stamp_s,
                              track.footprint_at(ref->stamp_s));
    const VoteResult& v = info.votes;
    if (v.voters < static_cast<std::uint32_t>(k.min_voters)) {
      info.vote = PointClass::kUnknown;
    } else if (v.dynamic_votes >= static_cast<std::uint32_t>(k.votes_abs) ||
               v.dynamic_votes >= k.votes_rel * v.voters) {
      info.vote = PointClass::kDynamic;
    } else {
      info.vote = PointClass::kStatic;
    }
    track.classification.add(info.vote, stamp, k.horizon_s, k.sticky_dynamic);
  }
}

Obstacle Perception::to_obstacle(Track& t, double stamp) const {
  Obstacle o;
  o.id = t.id;
  o.classification = t.classification.current();
  o.class_final = t.classification.is_final();
  o.lost = t.lost;
  o.position = t.filter.position();
  o.velocity = t.filter.velocity();
  const Eigen::Vector2d size = t.size.size();
  o.semi_axes = Eigen::Vector3d(size.x(), size.x(), size.y());
  o.inflation_m = config_.output.inflation_m;
  const Eigen::Vector2d v_xy = o.velocity.head<2>();
  if (v_xy.norm() > config_.output.heading_min_speed_mps) t.heading = Eigen::Vector3d(v_xy.x(), v_xy.y(), 0).normalized();
  o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(t.heading.y(), t.heading.x()), Eigen::Vector3d::UnitZ()));
  o.position_covariance = t.filter.position_covariance();
  o.velocity_covariance = t.filter.velocity_covariance();
  o.age_s = stamp - t.first_seen_s;
  o.point_count = t.lost ? 0 : t.point_count;
  o.history.assign(t.history.begin(), t.history.end());
  return o;
}

void Perception::build_outputs(double stamp) {
  scan_.stamp_s = stamp;
  scan_.frame_index = frame_index_;
  scan_.sensor_origin = T_world_camera_.translation();
  scan_.max_range_m = static_cast<float>(config_.projection.max_depth_m);
  scan_.points.clear();
  scan_.classes.clear();
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    const PointClass cls = tracker_.tracks()[track_of_cluster_[c]].classification.current();
    for (std::uint32_t i : clusters_[c].members) {
      scan_.points.push_back(voxels_[i]);
      scan_.classes.push_back(cls);
    }
  }

  obstacles_.stamp_s = stamp;
  obstacles_.frame_index = frame_index_;
  obstacles_.obstacles.clear();
  const bool all = config_.output.publish == OutputConfig::Publish::kAll;
  for (Track& t : tracker_.tracks()) {
    if (all || t.classification.current() == PointClass::kDynamic) obstacles_.obstacles.push_back(to_obstacle(t, stamp));
  }
}

MovingEllipsoid Obstacle::ellipsoid(double stamp_s) const {
  MovingEllipsoid e;
  e.position = position;
  e.velocity = velocity;
  e.semi_axes = semi_axes + Eigen::Vector3d::Constant(inflation_m);
  e.rotation = orientation.toRotationMatrix();
  e.stamp = stamp_s;
  return e;
}

}  // namespace kestrel::perception
