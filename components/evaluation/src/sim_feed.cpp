#include "kestrel/evaluation/sim_feed.hpp"

#include <cmath>

namespace kestrel::evaluation {

SimFeed::SimFeed(const sim::World& world, const sim::DepthCameraConfig& camera, const FlightOptions& path,
                 const DepthScanConfig& scan, const TruthObstacleConfig& obstacles)
    : world_(&world), camera_(world, camera), path_(world, path), builder_(scan), obstacles_(world, obstacles) {}

int SimFeed::frame_count() const { return static_cast<int>(std::floor(path_.duration_s() * rate_hz())) + 1; }

bool SimFeed::next(SimFeedFrame* f, bool keep_true_depth) {
  if (next_index_ >= frame_count()) return false;
  const int i = next_index_++;
  f->t_s = i / rate_hz();
  f->T_world_body = path_.pose(f->t_s);
  f->T_world_camera = f->T_world_body * camera_.config().T_body_camera;
  camera_.render(f->T_world_camera, f->t_s, &f->depth, keep_true_depth);
  builder_.build(f->depth.depth_mm.data(), camera_.config().intrinsics, f->T_world_camera, static_cast<std::uint32_t>(i),
                 f->t_s, &f->scan);
  f->raw_points = builder_.raw_points();
  f->obstacles = obstacles_.update(&f->scan, f->t_s);
  return true;
}

}  // namespace kestrel::evaluation
