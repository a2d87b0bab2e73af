// Re-Free (paper §III-C): a person stands in front of a wall, then walks away. Without Re-Free
// the cells where they stood stay occupied (a ghost); with it, once the tracker calls them
// dynamic, every cell of their history and current ellipsoid is free and no other cell changes.
// The same scenario runs through the dense local map and the global OctoMap, which must agree.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "kestrel/mapping/global_map.hpp"
#include "kestrel/mapping/local_map.hpp"

namespace kestrel::mapping {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;
using Key = std::tuple<int, int, int>;

const Vector3d kSensor(0.55, 0.05, 1.05);
constexpr double kFaceX = 2.85;  // the person's face towards the sensor (cell key x = 28)
constexpr double kWallX = 5.05;  // wall cells at key x = 50
constexpr double kHalfWidth = 0.2, kHeight = 1.8;

bool segment_meets_box(const Vector3d& a, const Vector3d& b, const Vector3d& lo, const Vector3d& hi) {
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double d = b[k] - a[k];
    if (d == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d, tb = (hi[k] - a[k]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// One frame: the wall (points every 5 cm) less what the person hides, plus the person's face.
Scan frame(double person_y, std::uint32_t index) {
  Scan s;
  s.frame_index = index;
  s.stamp_s = 0.1 * index;
  s.sensor_origin_m = kSensor;
  s.max_range_m = 8.0;
  const Vector3d body_lo(kFaceX, person_y - kHalfWidth, 0.0), body_hi(kFaceX + 0.3, person_y + kHalfWidth, kHeight);
  for (double y = -2.0; y <= 2.0; y += 0.05) {
    for (double z = 0.2; z <= 2.2; z += 0.05) {
      const Vector3d p(kWallX, y, z);
      if (segment_meets_box(kSensor, p, body_lo, body_hi)) continue;
      s.points_m.push_back(p.cast<float>());
      s.classes.push_back(PointClass::kStatic);
    }
  }
  for (double y = person_y - kHalfWidth + 0.025; y < person_y + kHalfWidth; y += 0.05) {
    for (double z = 0.025; z < kHeight; z += 0.05) {
      s.points_m.push_back(Vector3d(kFaceX, y, z).cast<float>());
      s.classes.push_back(PointClass::kDynamic);
    }
  }
  return s;
}

FootprintBox footprint(double person_y, double stamp) {
  FootprintBox b;
  b.stamp_s = stamp;
  b.center_m = Vector3d(kFaceX, person_y, kHeight / 2);
  b.half_extent_m = Vector3d(0.0, kHalfWidth - 0.025, kHeight / 2 - 0.025);  // the face points' bounding box
  return b;
}

// The person stands at y = -1.0 for 5 frames, then walks +0.25 m per frame for 6 frames.
struct Walk {
  std::vector<Scan> scans;
  ObstacleList obstacles;  // at the last frame: classified dynamic with the whole history
  Walk() {
    std::vector<double> ys(5, -1.0);
    for (int i = 1; i <= 6; ++i) ys.push_back(-1.0 + 0.25 * i);
    TrackedObstacle person;
    person.id = 7;
    person.classification = PointClass::kDynamic;
    person.class_final = true;
    for (std::size_t i = 0; i < ys.size(); ++i) {
      scans.push_back(frame(ys[i], static_cast<std::uint32_t>(i)));
      person.history.push_back(footprint(ys[i], scans.back().stamp_s));
    }
    person.ellipsoid.position = Vector3d(kFaceX + 0.15, ys.back(), kHeight / 2);
    person.ellipsoid.velocity = Vector3d(0.0, 2.5, 0.0);
    person.ellipsoid.semi_axes = Vector3d(0.35, 0.35, 1.0);
    person.ellipsoid.stamp = scans.back().stamp_s;
    obstacles.frame_index = scans.back().frame_index;
    obstacles.stamp_s = scans.back().stamp_s;
    obstacles.obstacles.push_back(person);
  }
  const TrackedObstacle& person() const { return obstacles.obstacles.front(); }
};

LocalMapConfig config() {
  LocalMapConfig c;
  c.size_m = Vector3d(6.4, 6.4, 3.2);  // keys x -2..61, y -32..31, z -6..25
  c.inflation_m = 0.0;
  return c;
}

// Cells inside the person's Re-Free region, computed here from the definitions: centre in the
// ellipsoid, or the cell box touching a footprint box.
bool in_refree_region(const Vector3i& k, const TrackedObstacle& ob, double stamp) {
  const Vector3d lo = k.cast<double>() * 0.1, hi = lo + Vector3d::Constant(0.1);
  if (ob.ellipsoid.contains(lo + Vector3d::Constant(0.05), stamp)) return true;
  for (const auto& b : ob.history) {
    const Vector3d blo = b.center_m - b.half_extent_m, bhi = b.center_m + b.half_extent_m;
    if ((lo.array() <= bhi.array()).all() && (hi.array() > blo.array()).all()) return true;
  }
  return false;
}

std::map<Key, float> cells(const LocalOccupancyMap& m) {
  std::map<Key, float> out;
  for (int z = 0; z < m.size().z(); ++z)
    for (int y = 0; y < m.size().y(); ++y)
      for (int x = 0; x < m.size().x(); ++x) {
        const Vector3i k = m.origin_key() + Vector3i(x, y, z);
        if (m.log_odds(k) != LocalOccupancyMap::kUnknown) out[{k.x(), k.y(), k.z()}] = m.log_odds(k);
      }
  return out;
}

TEST(Refree, ClearsAStandingThenWalkingAgentsCellsAndNothingElse) {
  const Walk walk;
  LocalOccupancyMap m(config(), Vector3d(3.0, 0.0, 1.0));
  for (const Scan& s : walk.scans) ASSERT_TRUE(m.integrate(s).accepted);
  const auto before = cells(m);

  // The ghost: where the person stood 6 frames ago (y = -1.0, face at key x = 28) is still
  // occupied: 5 hits clamp at 3.48, 6 misses take off only 2.43.
  int ghost = 0;
  for (int y = -11; y <= -9; ++y)
    for (int z = 2; z <= 15; ++z) ghost += m.model().occupied(m.log_odds(Vector3i(28, y, z)));
  EXPECT_GE(ghost, 30);
  // The wall is occupied.
  EXPECT_TRUE(m.occupied(Vector3d(kWallX, 1.55, 1.05)));

  const RefreeResult r = m.refree(walk.obstacles, RefreeConfig{});
  EXPECT_EQ(r.dynamic_applied, 1u);
  EXPECT_GT(r.occupied_freed, 100u);
  const auto after = cells(m);
  ASSERT_EQ(after.size(), before.size());  // Re-Free never makes an unknown cell known
  int freed = 0, region_cells = 0;
  for (const auto& [k, v] : before) {
    const Vector3i key(std::get<0>(k), std::get<1>(k), std::get<2>(k));
    if (in_refree_region(key, walk.person(), walk.obstacles.stamp_s)) {
      ++region_cells;
      EXPECT_FALSE(m.model().occupied(after.at(k))) << "ghost left at " << key.transpose();
      EXPECT_FLOAT_EQ(after.at(k), m.model().min());
      freed += m.model().occupied(v);
    } else {
      ASSERT_EQ(after.at(k), v) << "Re-Free touched " << key.transpose();
    }
  }
  EXPECT_EQ(static_cast<std::size_t>(freed), r.occupied_freed);
  EXPECT_GT(region_cells, 200);
  EXPECT_TRUE(m.occupied(Vector3d(kWallX, 1.55, 1.05)));
  EXPECT_TRUE(m.occupied(Vector3d(kWallX, -1.05, 1.05)));  // the wall behind where they stood
}

TEST(Refree, OnlyConfirmedDynamicObstaclesAreFreed) {
  const Walk walk;
  LocalOccupancyMap m(config(), Vector3d(3.0, 0.0, 1.0));
  for (const Scan& s : walk.scans) m.integrate(s);
  const auto before = cells(m);

  ObstacleList list = walk.obstacles;
  list.obstacles[0].classification = PointClass::kStatic;
  EXPECT_EQ(m.refree(list, RefreeConfig{}).dynamic_applied, 0u);
  list.obstacles[0].classification = PointClass::kUnknown;
  EXPECT_EQ(m.refree(list, RefreeConfig{}).dynamic_applied, 0u);
  // Dynamic but not final, with require_final_class: nothing; disabled: nothing.
  list.obstacles[0].classification = PointClass::kDynamic;
  list.obstacles[0].class_final = false;
  RefreeConfig strict;
  strict.require_final_class = true;
  EXPECT_EQ(m.refree(list, strict).dynamic_applied, 0u);
  RefreeConfig off;
  off.enabled = false;
  EXPECT_EQ(m.refree(list, off).dynamic_applied, 0u);
  EXPECT_EQ(cells(m), before);
}

TEST(Refree, LostObstacleFreesItsHistoryButNotItsPredictedEllipsoid) {
  const Walk walk;
  LocalOccupancyMap m(config(), Vector3d(3.0, 0.0, 1.0));
  for (const Scan& s : walk.scans) m.integrate(s);
  ObstacleList list = walk.obstacles;
  TrackedObstacle& ob = list.obstacles[0];
  ob.lost = true;
  ob.history.erase(ob.history.begin() + 1, ob.history.end());  // only the standing footprint
  ob.ellipsoid.position = Vector3d(kWallX, 1.55, 1.05);          // a prediction inside the wall
  ob.ellipsoid.velocity.setZero();
  m.refree(list, RefreeConfig{});
  EXPECT_FALSE(m.occupied(Vector3d(kFaceX, -1.05, 1.05)));  // history freed
  EXPECT_TRUE(m.occupied(Vector3d(kWallX, 1.55, 1.05)));    // wall kept
}

TEST(Refree, CorruptGeometryIsSkippedAndCounted) {
  const Walk walk;
  LocalOccupancyMap m(config(), Vector3d(3.0, 0.0, 1.0));
  for (const Scan& s : walk.scans) m.integrate(s);
  const auto before = cells(m);
  ObstacleList list = walk.obstacles;
  TrackedObstacle& ob = list.obstacles[0];
  ob.ellipsoid.semi_axes = Vector3d(1e9, 0.3, 0.3);  // oversized
  ob.history = {footprint(-1.0, 0.0), footprint(-0.5, 0.1)};
  ob.history[0].half_extent_m.x() = std::nan("");
  ob.history[1].center_m.y() = std::numeric_limits<double>::infinity();
  const RefreeResult r = m.refree(list, RefreeConfig{});
  EXPECT_EQ(r.invalid_skipped, 3u);
  EXPECT_EQ(r.cells_freed, 0u);
  EXPECT_EQ(cells(m), before);
}

TEST(Refree, LocalAndGlobalMapsAgreeCellForCell) {
  const Walk walk;
  LocalOccupancyMap local(config(), Vector3d(3.0, 0.0, 1.0));
  GlobalMap global(GlobalMapConfig{});
  for (const Scan& s : walk.scans) {
    const ScanResult a = local.integrate(s), b = global.integrate(s);
    ASSERT_EQ(a.cells_hit, b.cells_hit);  // every cell of this scene is inside the local grid
    ASSERT_EQ(a.cells_missed, b.cells_missed);
  }
  const RefreeResult ra = local.refree(walk.obstacles, RefreeConfig{});
  const RefreeResult rb = global.refree(walk.obstacles, RefreeConfig{});
  EXPECT_EQ(ra.cells_freed, rb.cells_freed);
  EXPECT_EQ(ra.occupied_freed, rb.occupied_freed);
  std::size_t compared = 0;
  for (int z = 0; z < local.size().z(); ++z)
    for (int y = 0; y < local.size().y(); ++y)
      for (int x = 0; x < local.size().x(); ++x) {
        const Vector3i k = local.origin_key() + Vector3i(x, y, z);
        const float a = local.log_odds(k);
        const std::optional<float> b = global.log_odds(k);
        ASSERT_EQ(a != LocalOccupancyMap::kUnknown, b.has_value()) << k.transpose();
        if (b) {
          ASSERT_EQ(a, *b) << k.transpose();  // bit-identical float log-odds
          ++compared;
        }
      }
  EXPECT_GT(compared, 5000u);
}

}  // namespace
}  // namespace kestrel::mapping
