// LocalOccupancyMap: ray casting with hand-derived answers and against an exhaustive
// segment/box test, max range, clamping, once-per-scan updates, bad input, scrolling, export.
#include "kestrel/mapping/local_map.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace kestrel::mapping {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector3i;
using ::testing::HasSubstr;

// Independently of the library: ln(p / (1 - p)).
double lo(double p) { return std::log(p / (1.0 - p)); }

LocalMapConfig small_config() {
  LocalMapConfig c;
  c.resolution_m = 0.1;
  c.size_m = Vector3d(4.0, 2.0, 2.0);  // 40 x 20 x 20 voxels
  c.inflation_m = 0.0;
  c.recenter_margin_m = 0.5;
  return c;
}

// Centred at (2, 1, 1): keys x 0..39, y 0..19, z 0..19.
LocalOccupancyMap small_map() { return LocalOccupancyMap(small_config(), Vector3d(2.0, 1.0, 1.0)); }

Scan scan_from(const Vector3d& origin, const std::vector<Vector3d>& points, double max_range = 10.0) {
  Scan s;
  s.sensor_origin_m = origin;
  s.max_range_m = max_range;
  for (const auto& p : points) s.points_m.push_back(p.cast<float>());
  return s;
}

// Every key of the map whose log-odds is not unknown.
std::map<std::tuple<int, int, int>, float> known_cells(const LocalOccupancyMap& m) {
  std::map<std::tuple<int, int, int>, float> out;
  const Vector3i o = m.origin_key();
  for (int z = 0; z < m.size().z(); ++z)
    for (int y = 0; y < m.size().y(); ++y)
      for (int x = 0; x < m.size().x(); ++x) {
        const Vector3i k = o + Vector3i(x, y, z);
        if (m.log_odds(k) != LocalOccupancyMap::kUnknown) out[{k.x(), k.y(), k.z()}] = m.log_odds(k);
      }
  return out;
}

TEST(LocalMap, OriginKeyCentresTheGrid) {
  const LocalOccupancyMap m = small_map();
  EXPECT_EQ(m.size(), Vector3i(40, 20, 20));
  EXPECT_EQ(m.origin_key(), Vector3i(0, 0, 0));  // key(2, 1, 1) = (20, 10, 10) minus half the size
  EXPECT_TRUE(m.origin_m().isZero());
}

TEST(LocalMap, SingleRayFreesTheCellsItCrossesAndMarksItsEnd) {
  LocalOccupancyMap m = small_map();
  // Along x from the centre of cell (0, 0, 0) to the centre of cell (10, 0, 0).
  const ScanResult r = m.integrate(scan_from(Vector3d(0.05, 0.05, 0.05), {Vector3d(1.05, 0.05, 0.05)}));
  ASSERT_TRUE(r.accepted) << r.refusal;
  EXPECT_EQ(r.hits, 1u);
  EXPECT_EQ(r.cells_hit, 1u);
  EXPECT_EQ(r.cells_missed, 10u);
  const auto cells = known_cells(m);
  ASSERT_EQ(cells.size(), 11u);
  for (int x = 0; x < 10; ++x) EXPECT_NEAR(cells.at({x, 0, 0}), lo(0.4), 1e-6) << x;
  EXPECT_NEAR(cells.at({10, 0, 0}), lo(0.7), 1e-6);
  EXPECT_TRUE(m.occupied(Vector3d(1.05, 0.05, 0.05)));
  EXPECT_FALSE(m.occupied(Vector3d(0.55, 0.05, 0.05)));
  EXPECT_TRUE(m.known(Vector3d(0.55, 0.05, 0.05)));
  EXPECT_FALSE(m.known(Vector3d(0.55, 0.15, 0.05)));
}

TEST(LocalMap, DiagonalRayCrossesTheHandDerivedCells) {
  LocalOccupancyMap m = small_map();
  // Lattice line (0.5, 0.5) -> (3.5, 2.5): x = 0.5 + 3t, y = 0.5 + 2t crosses x = 1, 2, 3 at
  // t = 1/6, 1/2, 5/6 and y = 1, 2 at t = 1/4, 3/4: cells (0,0) (1,0) (1,1) (2,1) (2,2), end (3,2).
  m.integrate(scan_from(Vector3d(0.05, 0.05, 0.05), {Vector3d(0.35, 0.25, 0.05)}));
  const auto cells = known_cells(m);
  const std::set<std::tuple<int, int, int>> expected_free = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}};
  ASSERT_EQ(cells.size(), 6u);
  for (const auto& c : expected_free) EXPECT_NEAR(cells.at(c), lo(0.4), 1e-6);
  EXPECT_NEAR(cells.at({3, 2, 0}), lo(0.7), 1e-6);
}

// Closed box [lo, hi] meets segment a -> b (slab test written independently of the library).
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

TEST(LocalMap, RandomRaysFreeExactlyTheCellsTheSegmentCrosses) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.3, 3.7), uy(0.2, 1.8), uz(0.2, 1.8);
  for (int n = 0; n < 60; ++n) {
    LocalOccupancyMap m = small_map();
    const Vector3d a(ux(rng), uy(rng), uz(rng));
    const Vector3d b = Vector3d(ux(rng), uy(rng), uz(rng)).cast<float>().cast<double>();  // points are float
    m.integrate(scan_from(a, {b}));
    const Vector3i end_key = m.key_of(b);
    const auto cells = known_cells(m);
    std::set<std::tuple<int, int, int>> expected;
    for (int z = 0; z < 20; ++z)
      for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 40; ++x) {
          const Vector3d lo_c = Vector3d(x, y, z) * 0.1;
          if (Vector3i(x, y, z) != end_key && segment_meets_box(a, b, lo_c, lo_c + Vector3d::Constant(0.1))) {
            expected.insert({x, y, z});
          }
        }
    std::set<std::tuple<int, int, int>> got_free;
    for (const auto& [k, v] : cells) {
      if (Vector3i(std::get<0>(k), std::get<1>(k), std::get<2>(k)) == end_key) {
        EXPECT_NEAR(v, lo(0.7), 1e-6);
      } else {
        EXPECT_NEAR(v, lo(0.4), 1e-6);
        got_free.insert(k);
      }
    }
    ASSERT_EQ(got_free, expected) << "ray " << n;
  }
}

TEST(LocalMap, RaysBeyondMaxRangeClearUpToItButMarkNothing) {
  LocalOccupancyMap m = small_map();
  const ScanResult r =
      m.integrate(scan_from(Vector3d(0.05, 0.05, 0.05), {Vector3d(1.05, 0.05, 0.05)}, /*max_range=*/0.5));
  EXPECT_EQ(r.hits, 0u);
  EXPECT_EQ(r.beyond_range, 1u);
  // The ray is cut at 0.55 m (cell 5): cells 0..4 free, cell 5 and beyond untouched.
  const auto cells = known_cells(m);
  ASSERT_EQ(cells.size(), 5u);
  for (int x = 0; x < 5; ++x) EXPECT_NEAR(cells.at({x, 0, 0}), lo(0.4), 1e-6);
  EXPECT_FALSE(m.known(Vector3d(1.05, 0.05, 0.05)));
}

TEST(LocalMap, LogOddsClampAndTheHandCountedNumberOfMissesFreesACell) {
  LocalOccupancyMap m = small_map();
  const Vector3d origin(0.05, 0.05, 0.05), target(1.05, 0.05, 0.05), beyond(2.05, 0.05, 0.05);
  const Vector3i key(10, 0, 0);
  // Hits add ln(0.7/0.3) = 0.8473 each up to ln(0.97/0.03) = 3.4761: 4 hits 3.389, the 5th clamps.
  for (int i = 1; i <= 4; ++i) {
    m.integrate(scan_from(origin, {target}));
    EXPECT_NEAR(m.log_odds(key), i * lo(0.7), 1e-5);
  }
  m.integrate(scan_from(origin, {target}));
  EXPECT_NEAR(m.log_odds(key), lo(0.97), 1e-6);
  m.integrate(scan_from(origin, {target}));
  EXPECT_NEAR(m.log_odds(key), lo(0.97), 1e-6);
  // Misses subtract 0.4055: 3.4761 / 0.4055 = 8.57, so 8 misses leave it occupied, the 9th frees it.
  for (int i = 1; i <= 8; ++i) m.integrate(scan_from(origin, {beyond}));
  EXPECT_TRUE(m.occupied(target));
  m.integrate(scan_from(origin, {beyond}));
  EXPECT_FALSE(m.occupied(target));
  EXPECT_NEAR(m.log_odds(key), lo(0.97) + 9 * lo(0.4), 1e-5);
  // ... down to ln(0.12/0.88) = -1.9924 and no lower.
  for (int i = 0; i < 20; ++i) m.integrate(scan_from(origin, {beyond}));
  EXPECT_NEAR(m.log_odds(key), lo(0.12), 1e-6);
}

TEST(LocalMap, EachCellIsUpdatedOncePerScanAndOccupiedWins) {
  LocalOccupancyMap m = small_map();
  const Vector3d origin(0.05, 0.05, 0.05);
  // 50 copies of one point, plus a longer ray through that point's cell: one hit, no miss there.
  std::vector<Vector3d> points(50, Vector3d(1.05, 0.05, 0.05));
  points.emplace_back(2.05, 0.05, 0.05);
  const ScanResult r = m.integrate(scan_from(origin, points));
  EXPECT_EQ(r.hits, 51u);
  EXPECT_EQ(r.cells_hit, 2u);
  EXPECT_EQ(r.cells_missed, 19u);  // cells 0..9 and 11..19
  EXPECT_NEAR(m.log_odds(Vector3i(10, 0, 0)), lo(0.7), 1e-6);
  EXPECT_NEAR(m.log_odds(Vector3i(5, 0, 0)), lo(0.4), 1e-6);
  EXPECT_NEAR(m.log_odds(Vector3i(15, 0, 0)), lo(0.4), 1e-6);
}

TEST(LocalMap, BadPointsAreCountedAndSkipped) {
  LocalOccupancyMap m = small_map();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Vector3d origin(0.0625, 0.0625, 0.0625);  // exact in float, so a point can sit on it
  Scan s = scan_from(origin, {Vector3d(nan, 0.1, 0.1), Vector3d(1.05, 0.05, 0.05), Vector3d(inf, 0, 0),
                              Vector3d(0.05, nan, 0.05), origin, Vector3d(-inf, -inf, inf)});
  s.classes = {PointClass::kStatic, PointClass::kDynamic, PointClass::kUnknown,
               PointClass::kStatic, PointClass::kStatic, PointClass::kDynamic};
  const ScanResult r = m.integrate(s);
  ASSERT_TRUE(r.accepted);
  EXPECT_EQ(r.points, 6u);
  EXPECT_EQ(r.invalid, 5u);  // four non-finite, one at the sensor origin
  EXPECT_EQ(r.hits, 1u);
  EXPECT_EQ(r.dynamic_points, 2u);
  EXPECT_EQ(known_cells(m).size(), 11u);  // the one good ray
  // A scan of nothing but NaN changes nothing.
  const auto before = known_cells(m);
  m.integrate(scan_from(origin, std::vector<Vector3d>(1000, Vector3d::Constant(nan))));
  EXPECT_EQ(known_cells(m), before);
}

TEST(LocalMap, MalformedScansAreRefusedAndTheMapIsKept) {
  LocalOccupancyMap m = small_map();
  m.integrate(scan_from(Vector3d(0.05, 0.05, 0.05), {Vector3d(1.05, 0.05, 0.05)}));
  const auto before = known_cells(m);
  const auto refusal = [&](const Scan& s) {
    const ScanResult r = m.integrate(s);
    EXPECT_FALSE(r.accepted);
    return r.refusal;
  };
  // Sensor origin outside the local map bounds.
  EXPECT_THAT(refusal(scan_from(Vector3d(50.0, 0.5, 0.5), {Vector3d(51.0, 0.5, 0.5)})),
              HasSubstr("outside the local map"));
  EXPECT_THAT(refusal(scan_from(Vector3d(1e300, 0.5, 0.5), {Vector3d(1.0, 0.5, 0.5)})),
              HasSubstr("outside the local map"));
  EXPECT_THAT(refusal(scan_from(Vector3d(std::nan(""), 0.5, 0.5), {Vector3d(1.0, 0.5, 0.5)})),
              HasSubstr("sensor origin is not finite"));
  EXPECT_THAT(refusal(scan_from(Vector3d(0.5, 0.5, 0.5), {Vector3d(1.0, 0.5, 0.5)}, std::nan(""))),
              HasSubstr("max_range_m"));
  EXPECT_THAT(refusal(scan_from(Vector3d(0.5, 0.5, 0.5), {Vector3d(1.0, 0.5, 0.5)}, -1.0)), HasSubstr("max_range_m"));
  Scan mismatched = scan_from(Vector3d(0.5, 0.5, 0.5), {Vector3d(1.0, 0.5, 0.5), Vector3d(1.0, 0.7, 0.5)});
  mismatched.classes = {PointClass::kStatic};
  EXPECT_THAT(refusal(mismatched), HasSubstr("1 classes for 2 points"));
  Scan huge;  // a corrupt message claiming 5 M points
  huge.sensor_origin_m = Vector3d(0.5, 0.5, 0.5);
  huge.max_range_m = 5.0;
  huge.points_m.assign(5u << 20, Vector3f(1.0f, 0.5f, 0.5f));
  EXPECT_THAT(refusal(huge), HasSubstr("more than the"));
  EXPECT_EQ(known_cells(m), before);
}

TEST(LocalMap, ScrollsWithTheVehicleKeepingCellsThatStayInside) {
  LocalOccupancyMap m = small_map();  // keys x 0..39, y 0..19, z 0..19, centre (2, 1, 1)
  // Mark a row of cells along x at y = z = 5 (keys 1..30) and read what is known.
  std::vector<Vector3d> pts;
  m.integrate(scan_from(Vector3d(0.15, 0.55, 0.55), {Vector3d(3.05, 0.55, 0.55)}));
  const auto before = known_cells(m);
  ASSERT_EQ(before.size(), 30u);  // keys 1..29 free, 30 occupied

  // Within the 0.5 m margin: no scroll.
  EXPECT_FALSE(m.recenter(Vector3d(2.4, 1.3, 0.6)));
  EXPECT_EQ(m.origin_key(), Vector3i(0, 0, 0));

  // Vehicle to (3.0, 1.2, 1.0): new centre key (30, 12, 10), origin key (10, 2, 0).
  EXPECT_TRUE(m.recenter(Vector3d(3.05, 1.25, 1.05)));
  EXPECT_EQ(m.origin_key(), Vector3i(10, 2, 0));
  const auto after = known_cells(m);
  // Keys 10..30 stay inside (x >= 10, y = 5 >= 2) with their values; keys 1..9 have left.
  ASSERT_EQ(after.size(), 21u);
  for (const auto& [k, v] : after) {
    EXPECT_GE(std::get<0>(k), 10);
    EXPECT_EQ(v, before.at(k));
  }
  // Every other cell, including all newly entered ones (keys x 40..49, y 20..21), is unknown.
  EXPECT_EQ(m.log_odds(Vector3i(45, 5, 5)), LocalOccupancyMap::kUnknown);
  EXPECT_EQ(m.log_odds(Vector3i(30, 21, 5)), LocalOccupancyMap::kUnknown);

  // And back: the cells that were never outside return, the rest are unknown.
  EXPECT_TRUE(m.recenter(Vector3d(2.0, 1.0, 1.0)));
  EXPECT_EQ(m.origin_key(), Vector3i(0, 0, 0));
  EXPECT_EQ(known_cells(m), after);

  // A jump farther than the grid keeps nothing; a non-finite position is ignored.
  EXPECT_TRUE(m.recenter(Vector3d(100.0, 1.0, 1.0)));
  EXPECT_TRUE(known_cells(m).empty());
  EXPECT_FALSE(m.recenter(Vector3d(std::nan(""), 1.0, 1.0)));
}

TEST(LocalMap, ExportMatchesCellStatesAndLocalGridInflation) {
  LocalMapConfig c = small_config();
  c.inflation_m = 0.25;
  LocalOccupancyMap m(c, Vector3d(2.0, 1.0, 1.0));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> ux(0.3, 3.8), uy(0.1, 1.9), uz(0.1, 1.9);
  for (int f = 0; f < 5; ++f) {
    std::vector<Vector3d> pts;
    for (int i = 0; i < 40; ++i) pts.emplace_back(ux(rng), uy(rng), uz(rng));
    m.integrate(scan_from(Vector3d(0.2, 1.0, 1.0), pts));
  }
  const LocalGrid g = m.to_local_grid();
  EXPECT_EQ(g.size(), m.size());
  EXPECT_TRUE(g.origin().isZero());
  EXPECT_EQ(g.inflation(), 0.25);
  LocalGrid reference(g.origin(), g.resolution(), g.size(), g.inflation());
  int occupied = 0;
  for (int z = 0; z < 20; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 40; ++x) {
        const Vector3i k(x, y, z);
        const float v = m.log_odds(k);
        const bool occ = v != LocalOccupancyMap::kUnknown && v >= 0.0f;
        ASSERT_EQ(g.occupied(k), occ);
        ASSERT_EQ(g.unknown(k), v == LocalOccupancyMap::kUnknown);
        reference.set_occupied(k, occ);
        occupied += occ;
      }
  EXPECT_GT(occupied, 50);
  reference.update_inflation();
  EXPECT_EQ(g.inflated_bits(), reference.inflated_bits());
}

TEST(LocalMap, ThreadCountDoesNotChangeTheResult) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> ux(-0.5, 4.5), uy(-0.5, 2.5), uz(-0.5, 2.5);
  std::vector<Scan> scans;
  for (int f = 0; f < 6; ++f) {
    std::vector<Vector3d> pts;
    for (int i = 0; i < 700; ++i) pts.emplace_back(ux(rng), uy(rng), uz(rng));  // some end outside the grid
    scans.push_back(scan_from(Vector3d(0.3 + 0.5 * f, 1.0, 1.0), pts, 3.0));
  }
  std::vector<std::map<std::tuple<int, int, int>, float>> results;
  for (int threads : {1, 2, 3, 5}) {
    LocalMapConfig c = small_config();
    c.threads = threads;
    LocalOccupancyMap m(c, Vector3d(2.0, 1.0, 1.0));
    std::size_t missed = 0;
    for (const Scan& s : scans) missed += m.integrate(s).cells_missed;
    EXPECT_GT(missed, 5000u);
    results.push_back(known_cells(m));
  }
  for (std::size_t i = 1; i < results.size(); ++i) EXPECT_EQ(results[i], results[0]) << "thread setting " << i;
}

TEST(LocalMap, ConfigErrorsNameTheField) {
  const auto message = [](LocalMapConfig c) {
    try {
      LocalOccupancyMap m(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  LocalMapConfig c = small_config();
  c.resolution_m = 0.0;
  EXPECT_THAT(message(c), HasSubstr("resolution_m"));
  c = small_config();
  c.occupancy.prob_hit = 0.4;
  EXPECT_THAT(message(c), HasSubstr("occupancy.prob_hit"));
  c = small_config();
  c.occupancy.clamp_max = 0.3;
  EXPECT_THAT(message(c), HasSubstr("occupied_threshold"));
  // A local map that does not fit: 1 km x 1 km x 100 m at 0.05 m is 8e11 voxels.
  c = small_config();
  c.size_m = Vector3d(1000, 1000, 100);
  c.resolution_m = 0.05;
  EXPECT_THAT(message(c), HasSubstr("over max_voxels"));
  c = small_config();
  c.recenter_margin_m = 1.5;
  EXPECT_THAT(message(c), HasSubstr("recenter_margin_m"));
  c = small_config();
  c.threads = 0;
  EXPECT_THAT(message(c), HasSubstr("threads"));
}

}  // namespace
}  // namespace kestrel::mapping
