// The map server's inputs from a simulated flight, in-process (map server issue, items 1-2):
// frame by frame, the vehicle on a ScriptedFlight, the D455 view rendered with noise by
// kestrel::sim::DepthCamera, turned into perception's Scan by DepthScanBuilder and paired with
// the obstacle list TruthObstacles makes from the agents' truth. What is truth-fed: the
// vehicle pose (exact, no odometry error), the point classes and the obstacle list; the scan's
// points come from the noisy rendered depth only.
// Not thread safe; frames come in order. The World must outlive it.
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include "kestrel/mapping/inputs.hpp"
#include "kestrel/evaluation/depth_scan.hpp"
#include "kestrel/evaluation/scripted_flight.hpp"
#include "kestrel/evaluation/truth_obstacles.hpp"
#include "kestrel/sim/depth_camera.hpp"

namespace kestrel::evaluation {

struct SimFeedFrame {
  double t_s = 0.0;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  // optical frame
  mapping::Scan scan;
  mapping::ObstacleList obstacles;
  std::size_t raw_points = 0;  // back-projected points before the voxel filter
  sim::DepthFrame depth;       // the rendered frame (true_depth_m too when asked)
};

class SimFeed {
 public:
  SimFeed(const sim::World& world, const sim::DepthCameraConfig& camera, const FlightOptions& path,
          const DepthScanConfig& scan, const TruthObstacleConfig& obstacles);

  int frame_count() const;  // frames over the path at the camera's rate
  double rate_hz() const { return camera_.config().rate_hz; }
  // The next frame (t = index / rate_hz); false after the last. keep_true_depth also renders
  // the noise-free depth into frame->depth.true_depth_m.
  bool next(SimFeedFrame* frame, bool keep_true_depth = false);

  const ScriptedFlight& path() const { return path_; }
  const sim::DepthCamera& camera() const { return camera_; }

 private:
  const sim::World* world_;
  sim::DepthCamera camera_;
  ScriptedFlight path_;
  DepthScanBuilder builder_;
  TruthObstacles obstacles_;
  int next_index_ = 0;
};

}  // namespace kestrel::evaluation
