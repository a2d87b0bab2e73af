// The perception pipeline of paper §III, one depth frame at a time, without DDS:
//   depth image + odometry -> points (world, ground cut) -> voxel filter
//   -> every filtered point votes against the frame delta earlier (motion_voting.hpp)
//   -> DBSCAN clusters -> dynamic tracks split their bodies out of merged clusters
//   -> visibility-aware cluster measurement -> occlusion-aware IMM tracking
//   -> per-cluster vote tallies and the class over t_h
//   -> moving ellipsoids (ObstacleArray) and the classified scan (Scan) for the map server.
//
// Feed odometry (T_world_body at its stamp, typically 100 Hz) with add_odometry() and frames
// with process(). A frame is processed only if it is sound — its size matches the camera,
// its stamp is after the previous frame's, its pose can be interpolated, its depth has
// returns and is not garbage; otherwise it is counted under its FrameStatus and skipped,
// and the state is left as it was. A frame stamp more than frame.time_reset_s backwards (a
// restarted simulator or replay) clears tracks and reference frames, an odometry stamp that
// far back clears the odometry buffer. Nothing in a frame's content makes it throw.
//
// The outputs of the last processed frame stay valid until the next process() call.
// Not thread safe: one thread owns a Perception.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "kestrel/common/camera.hpp"
#include "kestrel/perception/cluster_split.hpp"
#include "kestrel/perception/dbscan.hpp"
#include "kestrel/perception/health.hpp"
#include "kestrel/perception/motion_voting.hpp"
#include "kestrel/perception/perception_config.hpp"
#include "kestrel/perception/pose_buffer.hpp"
#include "kestrel/perception/tracker.hpp"
#include "kestrel/perception/types.hpp"
#include "kestrel/perception/voxel_filter.hpp"

namespace kestrel::perception {

// One cluster of the last frame, for evaluation and debugging.
struct ClusterInfo {
  ClusterMeasurement measurement;
  std::vector<std::uint32_t> members;  // indices into filtered_points()
  std::uint32_t track_id = 0;
  VoteResult votes;                    // all zero when there was no reference
  PointClass vote = PointClass::kUnknown;  // this frame's vote (kUnknown: undecided)
};

class Perception {
 public:
  explicit Perception(const PerceptionConfig& config);  // throws std::invalid_argument

  void add_odometry(const StampedPose& T_world_body);
  FrameStatus process(const DepthImageView& depth, const PinholeCamera& camera);
  void reset();  // forget tracks, references and odometry (counters stay)

  const Scan& scan() const { return scan_; }
  const ObstacleArray& obstacles() const { return obstacles_; }
  const PerceptionHealth& health() const { return health_; }
  PerceptionHealth& health() { return health_; }  // e.g. to clear the timing windows

  // Internals of the last processed frame.
  const std::vector<Eigen::Vector3f>& raw_points() const { return raw_points_; }
  const std::vector<Eigen::Vector3f>& filtered_points() const { return voxels_; }
  const std::vector<ClusterInfo>& clusters() const { return clusters_; }
  const std::vector<Track>& tracks() const { return tracker_.tracks(); }
  const Eigen::Isometry3d& T_world_camera() const { return T_world_camera_; }
  const PerceptionConfig& config() const { return config_; }

 private:
  FrameStatus check(const DepthImageView& depth, const PinholeCamera& camera);
  // The steps of process(), in order.
  FrameStatus project_frame(const DepthImageView& depth, const PinholeCamera& camera);
  void vote_points(double stamp_s);
  void form_clusters(double stamp_s);
  void measure_clusters(const DepthImageView& depth, const PinholeCamera& camera, double stamp_s);
  void keep_reference(const DepthImageView& depth, const PinholeCamera& camera);
  const ReferenceFrame* find_reference(double stamp_s) const;
  void classify(double stamp_s);
  void build_outputs(double stamp_s);
  Obstacle to_obstacle(Track& track, double stamp_s) const;

  PerceptionConfig config_;
  PoseBuffer poses_;
  VoxelFilter voxel_filter_;
  Dbscan dbscan_;
  Tracker tracker_;
  MotionVoter voter_;
  PerceptionHealth health_;

  bool have_stamp_ = false;
  double last_stamp_s_ = 0.0;
  std::uint32_t frame_index_ = 0;
  Eigen::Isometry3d T_world_camera_ = Eigen::Isometry3d::Identity();

  // Buffers reused frame to frame.
  std::vector<Eigen::Vector3f> raw_points_;
  std::vector<Eigen::Vector3f> voxels_;
  std::vector<std::uint32_t> voxel_counts_;
  std::vector<Eigen::Vector2f> voxel_z_;
  std::vector<int> labels_;
  std::vector<std::vector<std::uint32_t>> member_lists_;
  std::vector<BodyPrior> bodies_;
  const ReferenceFrame* reference_ = nullptr;  // this frame's, or null
  std::vector<PointVote> point_votes_;         // per filtered point
  std::vector<Eigen::Vector3f> occluders_;
  std::vector<ClusterInfo> clusters_;
  std::vector<ClusterMeasurement> measurements_;
  std::vector<int> track_of_cluster_;
  std::deque<std::unique_ptr<ReferenceFrame>> references_;  // oldest first
  std::vector<std::unique_ptr<ReferenceFrame>> spare_references_;

  Scan scan_;
  ObstacleArray obstacles_;
};

}  // namespace kestrel::perception
