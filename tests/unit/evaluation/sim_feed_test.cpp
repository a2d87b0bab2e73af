// The truth-fed inputs of the mapping tests and benchmarks (kestrel_mapping_sim_feed): depth ->
// scan against a slow reference, agent/box overlap against sampling, the truth obstacle list's
// classification and history timing, the voxel truth's flags on a hand-checked view, and the
// scripted path's clearance.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "kestrel/common/config.hpp"
#include "kestrel/evaluation/depth_scan.hpp"
#include "kestrel/evaluation/scripted_flight.hpp"
#include "kestrel/evaluation/sim_feed.hpp"
#include "kestrel/evaluation/truth_obstacles.hpp"
#include "kestrel/evaluation/voxel_truth.hpp"
#include "kestrel/sim/scenario.hpp"

namespace kestrel::evaluation {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector3i;

// A box 4-5 m ahead of the origin and one person walking along y = 3 at 1 m/s.
sim::World test_world() {
  const std::string yaml = R"(
name: feed_test
description: "one box, one walker"
seed: 1
duration_s: 10.0
bounds: {min: [-1.0, -5.0, 0.0], max: [12.0, 5.0, 3.0]}
floor: true
start: [0.0, 0.0, 1.0]
goal: [11.0, -4.0, 1.0]
vehicle: {radius_m: 0.2, v_max_mps: 1.0, a_max_mps2: 2.0}
static_obstacles:
  boxes:
    - {center: [4.5, 0.0, 1.0], size: [1.0, 2.0, 2.0]}
agents:
  explicit:
    - shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: constant_velocity
      start: [3.0, 3.0]
      velocity_mps: [1.0, 0.0]
)";
  return sim::World(sim::parse_scenario(Config::from_string(yaml, "feed_test.yaml")));
}

// Optical frame looking along world +x from p (no roll): x right = -y world, y down = -z world.
Eigen::Isometry3d camera_at(const Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_body_optical();
  T.translation() = p;
  return T;
}

TEST(DepthScan, MatchesASlowReferenceOnAWall) {
  const PinholeCamera cam = PinholeCamera::d455_848x480();
  std::vector<std::uint16_t> depth(static_cast<std::size_t>(cam.width) * cam.height, 2000);
  for (int u = 0; u < cam.width; ++u) {
    depth[10 * cam.width + u] = 200;   // nearer than min_depth_m: dropped
    depth[20 * cam.width + u] = 5500;  // farther than max_depth_m: dropped
    depth[30 * cam.width + u] = 0;     // no return
  }
  const Eigen::Isometry3d T = camera_at(Vector3d(0.0, 0.0, 1.0));
  const DepthScanConfig cfg;
  DepthScanBuilder builder(cfg);
  mapping::Scan scan;
  builder.build(depth.data(), cam, T, 3, 1.5, &scan);

  // Reference: every pixel, one std::map of voxels, the same filters written out plainly.
  std::map<std::tuple<int, int, int>, std::pair<Vector3d, int>> voxels;
  std::size_t raw = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const double z = depth[v * cam.width + u] / 1000.0;
      if (z < 0.3 || z > 5.0) continue;
      const Vector3d p = T * cam.back_project(u, v, z);
      if (p.z() < 0.15) continue;
      ++raw;
      const std::tuple<int, int, int> key{int(std::floor(p.x() / 0.1)), int(std::floor(p.y() / 0.1)),
                                          int(std::floor(p.z() / 0.1))};
      auto& cell = voxels.try_emplace(key, Vector3d::Zero(), 0).first->second;
      cell.first += p;
      ++cell.second;
    }
  std::vector<Vector3d> expected;
  for (const auto& [key, cell] : voxels)
    if (cell.second >= 2) expected.push_back(cell.first / cell.second);
  EXPECT_EQ(builder.raw_points(), raw);
  ASSERT_EQ(scan.points_m.size(), expected.size());
  std::vector<Vector3d> got;
  for (const Vector3f& p : scan.points_m) got.push_back(p.cast<double>());
  std::vector<bool> used(got.size(), false);
  for (const Vector3d& e : expected) {  // a one-to-one match, within float rounding
    std::size_t match = got.size();
    for (std::size_t i = 0; i < got.size() && match == got.size(); ++i) {
      if (!used[i] && (got[i] - e).norm() < 1e-5) match = i;
    }
    ASSERT_LT(match, got.size()) << "no output point at " << e.transpose();
    used[match] = true;
  }
  // Every point is on the wall x = 2 and above the ground cut.
  for (const Vector3d& p : got) {
    EXPECT_NEAR(p.x(), 2.0, 1e-5);
    EXPECT_GE(p.z(), 0.15);
  }
  EXPECT_EQ(scan.frame_index, 3u);
  EXPECT_DOUBLE_EQ(scan.stamp_s, 1.5);
  EXPECT_EQ(scan.sensor_origin_m, Vector3d(0.0, 0.0, 1.0));
  EXPECT_TRUE(scan.classes.empty());
  // The corner pixel's ray at 5 m depth: sqrt(1 + (424/426)^2 + (240/426)^2) * 5.
  EXPECT_NEAR(scan.max_range_m, 5.0 * std::sqrt(1.0 + std::pow(424.0 / 426, 2) + std::pow(240.0 / 426, 2)), 1e-6);

  // Buffers are reused: a second, emptier image gives only its own points.
  std::fill(depth.begin(), depth.end(), 0);
  builder.build(depth.data(), cam, T, 4, 1.6, &scan);
  EXPECT_TRUE(scan.points_m.empty());
  EXPECT_EQ(builder.raw_points(), 0u);
}

TEST(DepthScan, RefusesABadConfig) {
  DepthScanConfig c;
  c.pixel_stride = 0;
  EXPECT_THROW(DepthScanBuilder{c}, std::invalid_argument);
  c = DepthScanConfig{};
  c.max_depth_m = c.min_depth_m;
  EXPECT_THROW(DepthScanBuilder{c}, std::invalid_argument);
}

TEST(AgentOverlap, HandCases) {
  sim::AgentState e;
  e.shape = sim::AgentShape::kEllipsoid;
  e.position = Vector3d::Zero();
  e.semi_axes = Vector3d(0.3, 0.3, 0.9);
  const auto box = [](Vector3d lo, Vector3d hi) {
    sim::Aabb b;
    b.min = lo;
    b.max = hi;
    return b;
  };
  EXPECT_TRUE(agent_overlaps_box(e, box({0.29, -0.01, -0.01}, {0.31, 0.01, 0.01})));  // straddles the tip
  EXPECT_TRUE(agent_overlaps_box(e, box({0.3, 0.0, 0.0}, {0.4, 0.1, 0.1})));          // touches it
  EXPECT_FALSE(agent_overlaps_box(e, box({0.31, 0.0, 0.0}, {0.4, 0.1, 0.1})));
  EXPECT_TRUE(agent_overlaps_box(e, box({0.31, 0.0, 0.0}, {0.4, 0.1, 0.1}), 0.02));   // grown by 2 cm
  // A box at 45 degrees in xy: the ellipsoid's surface is at radius 0.3 there.
  const double r = 0.3 / std::sqrt(2.0);
  EXPECT_TRUE(agent_overlaps_box(e, box({r - 0.01, r - 0.01, 0}, {r + 0.1, r + 0.1, 0.1})));
  EXPECT_FALSE(agent_overlaps_box(e, box({r + 0.01, r + 0.01, 0}, {r + 0.1, r + 0.1, 0.1})));
  sim::AgentState c = e;
  c.shape = sim::AgentShape::kCylinder;
  c.position = Vector3d(0, 0, 0.85);
  c.semi_axes = Vector3d(0.25, 0.25, 0.85);  // z from 0 to 1.7
  EXPECT_TRUE(agent_overlaps_box(c, box({r - 0.1, 0.0, 1.6}, {r, 0.1, 1.8})));
  EXPECT_FALSE(agent_overlaps_box(c, box({0.0, 0.0, 1.71}, {0.1, 0.1, 1.8})));
  EXPECT_TRUE(agent_overlaps_box(c, box({0.0, 0.0, 1.71}, {0.1, 0.1, 1.8}), 0.02));
}

TEST(AgentOverlap, NeverMissesAnOverlapSamplingFinds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-0.6, 0.6), size(0.02, 0.3);
  for (const auto shape : {sim::AgentShape::kEllipsoid, sim::AgentShape::kCylinder}) {
    sim::AgentState a;
    a.shape = shape;
    a.position = Vector3d(0.0, 0.0, 0.9);
    a.semi_axes = Vector3d(0.3, 0.25, 0.9);
    if (shape == sim::AgentShape::kCylinder) a.semi_axes.y() = 0.3;
    int agree = 0, n = 400;
    for (int i = 0; i < n; ++i) {
      sim::Aabb b;
      b.min = a.position + Vector3d(pos(rng), pos(rng), 2 * pos(rng));
      b.max = b.min + Vector3d(size(rng), size(rng), size(rng));
      bool sampled = false;
      for (int x = 0; x <= 10 && !sampled; ++x)
        for (int y = 0; y <= 10 && !sampled; ++y)
          for (int z = 0; z <= 10 && !sampled; ++z) {
            const Vector3d p = b.min + (b.max - b.min).cwiseProduct(Vector3d(x, y, z) / 10.0);
            sampled = a.signed_distance(p) <= 0.0;
          }
      const bool exact = agent_overlaps_box(a, b);
      if (sampled) {
        EXPECT_TRUE(exact) << "box " << b.min.transpose() << " .. " << b.max.transpose();
      }
      agree += sampled == exact;
    }
    EXPECT_GE(agree, n * 95 / 100);  // the rest: overlaps thinner than the sampling step
  }
}

// Points on the walker's waist at t, n of them, plus two on the box.
mapping::Scan walker_scan(const sim::World& w, double t, std::uint32_t frame, int n) {
  mapping::Scan s;
  s.frame_index = frame;
  s.stamp_s = t;
  s.sensor_origin_m = Vector3d(0, 0, 1);
  s.max_range_m = 10;
  const sim::AgentState a = w.agent_states(t)[0];
  for (int i = 0; i < n; ++i) {
    const double th = M_PI + 0.1 * i;
    s.points_m.push_back((a.position + Vector3d(0.3 * std::cos(th), 0.3 * std::sin(th), 0.0)).cast<float>());
  }
  s.points_m.emplace_back(4.0f, 0.0f, 1.0f);
  s.points_m.emplace_back(4.0f, 0.5f, 1.0f);
  return s;
}

TEST(TruthObstacles, DynamicAfterObservedMotionWithHistoryAndLostTimeouts) {
  const sim::World w = test_world();
  TruthObstacles truth(w, TruthObstacleConfig{});
  const double dt = 1.0 / 30;
  for (int k = 0; k <= 40; ++k) {
    const double t = k * dt;
    mapping::Scan s = walker_scan(w, t, k, 10);
    const mapping::ObstacleList list = truth.update(&s, t);
    ASSERT_EQ(list.obstacles.size(), 1u) << k;
    const mapping::TrackedObstacle& o = list.obstacles[0];
    EXPECT_FALSE(o.lost);
    if (k <= 8) {
      EXPECT_EQ(o.classification, mapping::PointClass::kUnknown) << k;  // 0.27 s of motion seen
    }
    if (k >= 10) {
      EXPECT_EQ(o.classification, mapping::PointClass::kDynamic) << k;  // 0.33 s
    }
    EXPECT_EQ(s.classes[0], o.classification == mapping::PointClass::kDynamic ? mapping::PointClass::kDynamic
                                                                                : mapping::PointClass::kUnknown);
    EXPECT_EQ(s.classes[10], mapping::PointClass::kStatic);
    EXPECT_EQ(truth.agent_points(), 10u);
    // History: every observed frame of the last second, this one included; its box holds the
    // true body and every point.
    EXPECT_EQ(o.history.size(), static_cast<std::size_t>(std::min(k + 1, 31))) << k;
    const mapping::FootprintBox& f = o.history.back();
    const sim::AgentState a = w.agent_states(t)[0];
    EXPECT_TRUE(((f.center_m - f.half_extent_m).array() <= (a.position - a.semi_axes).array() + 1e-9).all());
    EXPECT_TRUE(((f.center_m + f.half_extent_m).array() >= (a.position + a.semi_axes).array() - 1e-9).all());
    for (int i = 0; i < 10; ++i) {
      EXPECT_TRUE(((s.points_m[i].cast<double>() - f.center_m).cwiseAbs().array() <= f.half_extent_m.array() + 1e-6).all());
    }
    EXPECT_NEAR((o.ellipsoid.position - a.position).norm(), 0.0, 1e-12);
  }
  // Four points are fewer than min_points: not observed, so lost (history kept), then dropped.
  for (int k = 41; k <= 72; ++k) {
    const double t = k * dt;
    mapping::Scan s = walker_scan(w, t, k, 4);
    const mapping::ObstacleList list = truth.update(&s, t);
    if (k <= 70) {  // up to 0.97 s after the last observation
      ASSERT_EQ(list.obstacles.size(), 1u) << k;
      EXPECT_TRUE(list.obstacles[0].lost);
      EXPECT_EQ(list.obstacles[0].classification, mapping::PointClass::kDynamic);  // sticky
      EXPECT_EQ(list.obstacles[0].history.size(), static_cast<std::size_t>(31 - (k - 40))) << k;
    }
    if (k == 72) {
      EXPECT_TRUE(list.obstacles.empty());  // 1.07 s: gone
    }
  }
}

TEST(VoxelTruth, FlagsOfAViewOfABox) {
  const sim::World w = test_world();
  VoxelTruth truth(w, 0.1, Vector3i(-10, -50, 0), Vector3i(119, 49, 29), 0.1);
  EXPECT_TRUE(truth.flags({40, 0, 10}) & VoxelTruth::kStatic);
  EXPECT_TRUE(truth.flags({49, 9, 19}) & VoxelTruth::kStatic);
  EXPECT_FALSE(truth.flags({38, 0, 10}) & VoxelTruth::kStatic);
  EXPECT_FALSE(truth.flags({40, 12, 10}) & VoxelTruth::kStatic);
  EXPECT_TRUE(truth.near_static({38, 0, 10}) == false && truth.near_static({39, 0, 10}));

  sim::DepthCameraConfig cc;
  cc.noise.enabled = false;
  sim::DepthCamera cam(w, cc);
  sim::DepthFrame frame;
  const Eigen::Isometry3d T = camera_at(Vector3d(0.05, 0.05, 1.05));
  cam.render(T, 0.0, &frame, /*keep_true_depth=*/true);
  const VoxelTruth::KeyRange grid{Vector3i(-10, -50, 0), Vector3i(30, 49, 29)};
  truth.add_view(frame.true_depth_m, cc.intrinsics, T, DepthScanConfig{}, &grid);
  const auto has = [&](Vector3i k, std::uint8_t f) { return (truth.flags(k) & f) != 0; };
  EXPECT_TRUE(has({40, 0, 10}, VoxelTruth::kSeenSurface));          // the face x = 4.0, straight ahead
  EXPECT_FALSE(has({40, 0, 10}, VoxelTruth::kSeenSurfaceInGrid));   // seen while outside the grid
  EXPECT_TRUE(has({20, 0, 10}, VoxelTruth::kSeenFree | VoxelTruth::kSeenFreeInGrid));
  EXPECT_TRUE(has({38, 0, 10}, VoxelTruth::kSeenFree));             // centre 3.85: 0.15 m in front
  EXPECT_FALSE(has({39, 0, 10}, VoxelTruth::kSeenFree));            // within half a diagonal of the face
  EXPECT_EQ(truth.flags({45, 0, 10}) & (VoxelTruth::kSeenFree | VoxelTruth::kSeenSurface), 0);  // inside the box
  EXPECT_EQ(truth.flags({2, 0, 10}) & VoxelTruth::kSeenFree, 0);   // nearer than min_depth_m
  EXPECT_EQ(truth.flags({20, 0, 1}) & VoxelTruth::kSeenFree, 0);   // towards the floor: no kept return
  EXPECT_EQ(truth.flags({20, 0, 10}) & VoxelTruth::kSwept, 0);

  // The walker at t = 0 stands at (3, 3), semi-axes 0.3 x 0.3 x 0.9, grown by 0.1.
  truth.add_agents(w.agent_states(0.0));
  EXPECT_TRUE(has({30, 30, 9}, VoxelTruth::kSwept));
  EXPECT_TRUE(has({33, 30, 9}, VoxelTruth::kSwept));   // x in [3.3, 3.4): within 0.4 of the centre
  EXPECT_FALSE(has({34, 30, 9}, VoxelTruth::kSwept));  // x >= 3.4
  EXPECT_TRUE(truth.agent_here(w.agent_states(0.0), {30, 30, 9}));
  EXPECT_FALSE(truth.agent_here(w.agent_states(2.0), {30, 30, 9}));  // it has walked 2 m on
}

TEST(ScriptedFlight, TheMapsPathKeepsItsClearanceFromStartToGoalAtConstantSpeed) {
  const sim::World w = sim::load_world("paper_table1");
  const FlightOptions o = map_flight_options();
  const ScriptedFlight path(w, o);
  EXPECT_NEAR((path.position(0.0) - Vector3d(w.start().x(), w.start().y(), o.height_m)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((path.position(path.duration_s()) - Vector3d(w.goal().x(), w.goal().y(), o.height_m)).norm(), 0.0, 1e-9);
  EXPECT_GE(path.length_m(), (w.goal() - w.start()).norm());
  EXPECT_NEAR(path.duration_s(), path.length_m() / o.speed_mps, 1e-9);
  for (double t = 0.0; t < path.duration_s(); t += 0.05) {
    const Vector3d p = path.position(t);
    EXPECT_GE(w.static_signed_distance(p), 0.5) << "t " << t;
    EXPECT_LE((path.position(t + 0.05) - p).norm(), o.speed_mps * 0.05 + 1e-9);
    // Level, facing roughly along the motion.
    const Eigen::Matrix3d R = path.pose(t).linear();
    EXPECT_NEAR(R(2, 2), 1.0, 1e-12);
  }
}

TEST(SimFeed, FramesOfPaperTable1) {
  const sim::World w = sim::load_world("paper_table1");
  SimFeed feed(w, sim::DepthCameraConfig{}, map_flight_options(), DepthScanConfig{}, TruthObstacleConfig{});
  EXPECT_EQ(feed.frame_count(), static_cast<int>(std::floor(feed.path().duration_s() * 30.0)) + 1);
  SimFeedFrame f;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(feed.next(&f));
    EXPECT_NEAR(f.t_s, i / 30.0, 1e-12);
    EXPECT_EQ(f.scan.frame_index, static_cast<std::uint32_t>(i));
    EXPECT_GT(f.scan.points_m.size(), 100u);
    EXPECT_EQ(f.scan.classes.size(), f.scan.points_m.size());
    EXPECT_NEAR((f.scan.sensor_origin_m - (f.T_world_body * Vector3d(0.1, 0.0, 0.0))).norm(), 0.0, 1e-12);
    EXPECT_EQ(f.obstacles.frame_index, f.scan.frame_index);
  }
}

}  // namespace
}  // namespace kestrel::evaluation
