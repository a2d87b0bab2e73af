// LocalGrid: index math against the message layout, inflation against brute force over
// integer offsets, segment_free against an exhaustive box test and dense sampling,
// from_bits round trip and its size errors, rasterize against a per-voxel box test.
#include "kestrel/mapping/local_grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

namespace kestrel::mapping {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;
using ::testing::HasSubstr;

bool bit(const std::vector<uint8_t>& bytes, std::size_t b) { return (bytes[b / 8] >> (b % 8)) & 1; }

// Does the closed box [lo, hi] meet the segment a -> b? (slab test, independent of the grid code)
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

TEST(LocalGrid, StartsFreeAndUnknownWithMessageSizedBitsets) {
  // 5 x 3 x 3 = 45 voxels -> ceil(45 / 8) = 6 bytes, padding bits (45..47) zero.
  LocalGrid grid(Vector3d(1.0, 2.0, 3.0), 0.5, Vector3i(5, 3, 3), 0.0);
  EXPECT_EQ(grid.voxel_count(), 45u);
  ASSERT_EQ(grid.occupied_bits().size(), 6u);
  ASSERT_EQ(grid.inflated_bits().size(), 6u);
  ASSERT_EQ(grid.unknown_bits().size(), 6u);
  for (std::size_t b = 0; b < 45; ++b) {
    EXPECT_TRUE(bit(grid.unknown_bits(), b));
    EXPECT_FALSE(bit(grid.occupied_bits(), b));
  }
  EXPECT_EQ(grid.unknown_bits()[5], 0x1F);  // bits 40..44 set, 45..47 padding clear
  EXPECT_TRUE(grid.max_corner().isApprox(Vector3d(3.5, 3.5, 4.5)));
}

TEST(LocalGrid, RejectsBadGeometryWithClearMessages) {
  const auto message = [](auto&& make) {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message([] { LocalGrid(Vector3d::Zero(), 0.0, Vector3i(1, 1, 1), 0.0); }), HasSubstr("resolution_m"));
  EXPECT_THAT(message([] { LocalGrid(Vector3d::Zero(), std::nan(""), Vector3i(1, 1, 1), 0.0); }),
              HasSubstr("resolution_m"));
  EXPECT_THAT(message([] { LocalGrid(Vector3d::Zero(), 0.1, Vector3i(4, 0, 1), 0.0); }), HasSubstr("size"));
  EXPECT_THAT(message([] { LocalGrid(Vector3d::Zero(), 0.1, Vector3i(4, 4, 4), -0.1); }), HasSubstr("inflation_m"));
  EXPECT_THAT(message([] { LocalGrid(Vector3d(0, std::nan(""), 0), 0.1, Vector3i(4, 4, 4), 0.1); }),
              HasSubstr("origin_m"));
  // 2^31-1 cubed would overflow a naive product; 1024^3 = 1 G exceeds the 64 M default.
  EXPECT_THAT(message([] { LocalGrid(Vector3d::Zero(), 0.1, Vector3i(1 << 30, 1 << 30, 1 << 30), 0.0); }),
              HasSubstr("exceed the limit"));
  EXPECT_THAT(message([] { LocalGrid(Vector3d::Zero(), 0.1, Vector3i(1024, 1024, 1024), 0.0); }),
              HasSubstr("67108864"));
  EXPECT_THAT(message([] { LocalGrid(Vector3d::Zero(), 0.1, Vector3i(10, 10, 10), 0.0, 999); }),
              HasSubstr("exceed the limit of 999"));
}

TEST(LocalGrid, IndexMathFollowsTheMessageLayout) {
  const Vector3d origin(-2.0, 1.0, 0.5);
  LocalGrid grid(origin, 0.25, Vector3i(7, 5, 3), 0.0);
  Vector3i idx;
  // Point 0.3 m, 0.6 m, 0.55 m past the origin -> voxel (1, 2, 2) at 0.25 m.
  ASSERT_TRUE(grid.index_of(origin + Vector3d(0.3, 0.6, 0.55), &idx));
  EXPECT_EQ(idx, Vector3i(1, 2, 2));
  EXPECT_TRUE(grid.center_of(idx).isApprox(origin + Vector3d(0.375, 0.625, 0.625)));
  ASSERT_TRUE(grid.index_of(origin, &idx));
  EXPECT_EQ(idx, Vector3i(0, 0, 0));
  // The max corner and anything beyond is outside (half-open voxels), as is NaN.
  EXPECT_FALSE(grid.inside(grid.max_corner()));
  EXPECT_FALSE(grid.inside(origin + Vector3d(-1e-9, 0.1, 0.1)));
  EXPECT_FALSE(grid.inside(Vector3d(std::nan(""), 1.1, 0.6)));
  EXPECT_FALSE(grid.inside(Vector3d(1e300, 1.1, 0.6)));
  EXPECT_TRUE(grid.inside(grid.max_corner() - Vector3d::Constant(1e-9)));

  // Every voxel's bit sits at ix + sx * (iy + sy * iz).
  for (int z = 0; z < 3; ++z) {
    for (int y = 0; y < 5; ++y) {
      for (int x = 0; x < 7; ++x) {
        LocalGrid g(origin, 0.25, Vector3i(7, 5, 3), 0.0);
        g.set_occupied(Vector3i(x, y, z), true);
        g.set_unknown(Vector3i(x, y, z), false);
        const std::size_t b = static_cast<std::size_t>(x + 7 * (y + 5 * z));
        for (std::size_t other = 0; other < 105; ++other) {
          ASSERT_EQ(bit(g.occupied_bits(), other), other == b);
          ASSERT_EQ(bit(g.unknown_bits(), other), other != b);
        }
        EXPECT_TRUE(g.occupied(g.center_of(Vector3i(x, y, z))));
        EXPECT_FALSE(g.unknown(g.center_of(Vector3i(x, y, z))));
        EXPECT_EQ(g.linear_index(Vector3i(x, y, z)), b);
      }
    }
  }
}

TEST(LocalGrid, OutsideIsFreeButUnknown) {
  LocalGrid grid(Vector3d::Zero(), 0.1, Vector3i(4, 4, 4), 0.2);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) grid.set_occupied(Vector3i(x, y, z), true);
  grid.update_inflation();
  const Vector3d outside(-0.05, 0.2, 0.2);
  EXPECT_FALSE(grid.occupied(outside));
  EXPECT_FALSE(grid.inflated(outside));
  EXPECT_TRUE(grid.unknown(outside));
  EXPECT_TRUE(grid.inflated(Vector3d(0.05, 0.2, 0.2)));
}

// Inflation of one voxel by r: exactly the voxels whose centres are within r, counted by hand:
// r = 0 -> 1; 0.1 m -> 7 (face neighbours); 0.15 m -> 19 (+ 12 edge neighbours, |d|^2 = 2);
// 0.2 m -> 33 (+8 corners at 3, +6 at 4); 0.3 m -> 123 lattice points with |d|^2 <= 9.
class SingleVoxelInflation : public ::testing::TestWithParam<std::tuple<double, int>> {};

TEST_P(SingleVoxelInflation, YieldsExactlyTheVoxelsWithinRadius) {
  const auto [radius_m, expected_count] = GetParam();
  const Vector3i size(13, 13, 13);
  LocalGrid grid(Vector3d(-0.65, -0.65, -0.65), 0.1, size, radius_m);
  const Vector3i c(6, 6, 6);
  grid.set_occupied(c, true);
  grid.update_inflation();
  int count = 0;
  for (int z = 0; z < 13; ++z) {
    for (int y = 0; y < 13; ++y) {
      for (int x = 0; x < 13; ++x) {
        const Vector3i d = Vector3i(x, y, z) - c;
        // Integer offsets: the centre distance is 0.1 m * |d|, compared without rounding issues.
        const double dist_vox_sq = d.squaredNorm();
        const bool within = dist_vox_sq <= (radius_m / 0.1) * (radius_m / 0.1) + 1e-6;
        EXPECT_EQ(grid.inflated(Vector3i(x, y, z)), within) << x << "," << y << "," << z << " r=" << radius_m;
        count += grid.inflated(Vector3i(x, y, z)) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(count, expected_count);
  EXPECT_TRUE(grid.occupied(c));
  EXPECT_FALSE(grid.occupied(Vector3i(6, 6, 7)));  // inflation leaves `occupied` alone
}

INSTANTIATE_TEST_SUITE_P(Radii, SingleVoxelInflation,
                         ::testing::Values(std::make_tuple(0.0, 1), std::make_tuple(0.1, 7),
                                           std::make_tuple(0.15, 19), std::make_tuple(0.2, 33),
                                           std::make_tuple(0.3, 123)));

TEST(LocalGrid, InflationOfRandomVoxelsMatchesBruteForceAcrossWordsAndEdges) {
  // 70 voxels along x: rows span two 64-bit words; occupied voxels touch every face.
  const Vector3i size(70, 9, 7);
  LocalGrid grid(Vector3d(0.3, -0.2, 1.0), 0.1, size, 0.27);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> ux(0, 69), uy(0, 8), uz(0, 6);
  std::vector<Vector3i> occ = {Vector3i(0, 0, 0), Vector3i(69, 8, 6), Vector3i(63, 4, 3), Vector3i(64, 4, 3)};
  for (int i = 0; i < 25; ++i) occ.emplace_back(ux(rng), uy(rng), uz(rng));
  for (const auto& o : occ) grid.set_occupied(o, true);
  grid.update_inflation();
  const double r_vox_sq = 2.7 * 2.7;
  for (int z = 0; z < size.z(); ++z) {
    for (int y = 0; y < size.y(); ++y) {
      for (int x = 0; x < size.x(); ++x) {
        bool expected = false;
        for (const auto& o : occ) expected = expected || (Vector3i(x, y, z) - o).squaredNorm() <= r_vox_sq;
        ASSERT_EQ(grid.inflated(Vector3i(x, y, z)), expected) << x << "," << y << "," << z;
      }
    }
  }
  // Re-running after clearing a voxel removes its ball.
  for (const auto& o : occ) grid.set_occupied(o, false);
  grid.update_inflation();
  for (std::size_t b = 0; b < grid.inflated_bits().size(); ++b) ASSERT_EQ(grid.inflated_bits()[b], 0);
}

struct SegmentFixture {
  LocalGrid grid{Vector3d(-1.13, 0.31, -0.52), 0.1, Vector3i(23, 17, 11), 0.0};
  SegmentFixture() {
    std::mt19937 rng(42);
    std::bernoulli_distribution occ(0.02), known(0.7);
    for (int z = 0; z < 11; ++z)
      for (int y = 0; y < 17; ++y)
        for (int x = 0; x < 23; ++x) {
          grid.set_occupied(Vector3i(x, y, z), occ(rng));
          grid.set_unknown(Vector3i(x, y, z), !known(rng));
        }
    grid.update_inflation();  // inflation 0: inflated == occupied
  }
  // Exhaustive: blocked iff a voxel whose closed box meets the segment is inflated (or unknown).
  bool brute_force_free(const Vector3d& a, const Vector3d& b, bool unknown_is_occupied) const {
    for (int z = 0; z < 11; ++z)
      for (int y = 0; y < 17; ++y)
        for (int x = 0; x < 23; ++x) {
          const Vector3i i(x, y, z);
          const Vector3d lo = grid.center_of(i) - Vector3d::Constant(0.05);
          const Vector3d hi = grid.center_of(i) + Vector3d::Constant(0.05);
          if (!segment_meets_box(a, b, lo, hi)) continue;
          if (grid.inflated(i) || (unknown_is_occupied && grid.unknown(i))) return false;
        }
    return true;
  }
};

TEST(LocalGrid, SegmentFreeMatchesExhaustiveBoxTestAndDenseSampling) {
  SegmentFixture f;
  std::mt19937 rng(3);
  // End points range past the grid (x -1.13..1.17, y 0.31..2.01, z -0.52..0.58) on every side.
  std::uniform_real_distribution<double> ux(-1.6, 1.6), uy(-0.2, 2.5), uz(-1.0, 1.0);
  int free_count = 0, blocked_count = 0;
  for (int n = 0; n < 1500; ++n) {
    const Vector3d a(ux(rng), uy(rng), uz(rng));
    Vector3d b(ux(rng), uy(rng), uz(rng));
    if (n % 10 == 0) b = a + Vector3d(0.31, 0.0, 0.0) * (n % 3 == 0 ? -1.0 : 1.0);  // axis-parallel
    if (n % 17 == 0) b = a;                                                           // a point
    for (bool unknown_is_occupied : {false, true}) {
      const bool fast = f.grid.segment_free(a, b, unknown_is_occupied);
      ASSERT_EQ(fast, f.brute_force_free(a, b, unknown_is_occupied)) << "segment " << n;
      (fast ? free_count : blocked_count)++;
      // Dense sampling finds a subset of the crossed voxels: any blocked sample means not free.
      bool sampled_blocked = false;
      for (int s = 0; s <= 4000 && !sampled_blocked; ++s) {
        const Vector3d p = a + (b - a) * (s / 4000.0);
        Vector3i i;
        if (!f.grid.index_of(p, &i)) continue;
        sampled_blocked = f.grid.inflated(i) || (unknown_is_occupied && f.grid.unknown(i));
      }
      if (sampled_blocked) {
        ASSERT_FALSE(fast) << "segment " << n;
      }
    }
  }
  // Both answers occur often, so the comparison means something.
  EXPECT_GT(free_count, 300);
  EXPECT_GT(blocked_count, 300);
}

TEST(LocalGrid, SegmentFreeHandCases) {
  LocalGrid grid(Vector3d::Zero(), 1.0, Vector3i(5, 5, 5), 0.0);
  grid.set_occupied(Vector3i(2, 2, 2), true);
  grid.update_inflation();
  EXPECT_FALSE(grid.segment_free(Vector3d(0.5, 2.5, 2.5), Vector3d(4.5, 2.5, 2.5)));
  EXPECT_TRUE(grid.segment_free(Vector3d(0.5, 1.5, 2.5), Vector3d(4.5, 1.5, 2.5)));
  // Ends before the voxel / starts after it.
  EXPECT_TRUE(grid.segment_free(Vector3d(0.5, 2.5, 2.5), Vector3d(1.9, 2.5, 2.5)));
  EXPECT_TRUE(grid.segment_free(Vector3d(3.1, 2.5, 2.5), Vector3d(4.9, 2.5, 2.5)));
  // Entirely outside the grid, even through where an obstacle would be if the grid were bigger.
  EXPECT_TRUE(grid.segment_free(Vector3d(-3, 2.5, 2.5), Vector3d(-1, 2.5, 2.5)));
  // From outside into the voxel.
  EXPECT_FALSE(grid.segment_free(Vector3d(-3, 2.5, 2.5), Vector3d(2.5, 2.5, 2.5)));
  // Diagonal through the centre, and a point inside it.
  EXPECT_FALSE(grid.segment_free(Vector3d(0.2, 0.3, 0.1), Vector3d(4.8, 4.7, 4.9)));
  EXPECT_FALSE(grid.segment_free(Vector3d(2.5, 2.5, 2.5), Vector3d(2.5, 2.5, 2.5)));
  // Non-finite input is never free; unknown blocks only when asked.
  EXPECT_FALSE(grid.segment_free(Vector3d(std::nan(""), 0, 0), Vector3d(1, 1, 1)));
  EXPECT_TRUE(grid.segment_free(Vector3d(0.5, 0.5, 0.5), Vector3d(0.5, 4.5, 0.5), false));
  EXPECT_FALSE(grid.segment_free(Vector3d(0.5, 0.5, 0.5), Vector3d(0.5, 4.5, 0.5), true));
}

TEST(LocalGrid, FromBitsRoundTrip) {
  const Vector3i size(11, 6, 5);  // 330 voxels -> 42 bytes, 6 padding bits
  LocalGrid grid(Vector3d(0.5, -1.0, 0.2), 0.2, size, 0.4);
  std::mt19937 rng(11);
  std::bernoulli_distribution coin(0.1);
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 11; ++x) {
        grid.set_occupied(Vector3i(x, y, z), coin(rng));
        grid.set_unknown(Vector3i(x, y, z), coin(rng));
      }
  grid.update_inflation();
  const LocalGrid copy = LocalGrid::from_bits(grid.origin(), grid.resolution(), grid.size(), grid.inflation(),
                                              grid.occupied_bits(), grid.inflated_bits(), grid.unknown_bits());
  EXPECT_EQ(copy.occupied_bits(), grid.occupied_bits());
  EXPECT_EQ(copy.inflated_bits(), grid.inflated_bits());
  EXPECT_EQ(copy.unknown_bits(), grid.unknown_bits());
  EXPECT_EQ(copy.size(), size);
  EXPECT_EQ(copy.inflation(), 0.4);
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 11; ++x) {
        const Vector3d p = grid.center_of(Vector3i(x, y, z));
        ASSERT_EQ(copy.occupied(p), grid.occupied(p));
        ASSERT_EQ(copy.inflated(p), grid.inflated(p));
        ASSERT_EQ(copy.unknown(p), grid.unknown(p));
      }
}

TEST(LocalGrid, FromBitsRejectsWrongLengthsAndClearsPadding) {
  const Vector3i size(11, 6, 5);  // 42 bytes
  const std::vector<uint8_t> ok(42, 0), short_bits(41, 0), long_bits(43, 0);
  try {
    LocalGrid::from_bits(Vector3d::Zero(), 0.2, size, 0.4, ok, short_bits, ok);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'inflated' has 41 bytes, expected 42"));
  }
  EXPECT_THROW(LocalGrid::from_bits(Vector3d::Zero(), 0.2, size, 0.4, long_bits, ok, ok), std::invalid_argument);
  EXPECT_THROW(LocalGrid::from_bits(Vector3d::Zero(), 0.2, size, 0.4, ok, ok, {}), std::invalid_argument);
  EXPECT_THROW(LocalGrid::from_bits(Vector3d::Zero(), -0.2, size, 0.4, ok, ok, ok), std::invalid_argument);
  const std::vector<uint8_t> ones(42, 0xFF);
  const LocalGrid g = LocalGrid::from_bits(Vector3d::Zero(), 0.2, size, 0.4, ones, ones, ones);
  EXPECT_EQ(g.occupied_bits().back(), 0x03);  // 330 = 41 * 8 + 2: two valid bits in the last byte
}

TEST(LocalGrid, RasterizeMarksExactlyTheVoxelsABoxIntersects) {
  LocalGrid grid(Vector3d(-1.0, -1.0, 0.0), 0.1, Vector3i(20, 20, 10), 0.1);
  // A box from (-0.37, 0.12, 0.25) to (0.04, 0.51, 0.66): x voxels 6..10, y 11..15, z 2..6.
  const Vector3d bmin(-0.37, 0.12, 0.25), bmax(0.04, 0.51, 0.66);
  int calls = 0;
  rasterize(&grid, [&](const Vector3d& lo, const Vector3d& hi) {
    ++calls;
    return (lo.array() <= bmax.array()).all() && (hi.array() >= bmin.array()).all();
  });
  int occupied = 0;
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 20; ++x) {
        const Vector3i i(x, y, z);
        const bool expected = x >= 6 && x <= 10 && y >= 11 && y <= 15 && z >= 2 && z <= 6;
        ASSERT_EQ(grid.occupied(i), expected) << x << "," << y << "," << z;
        ASSERT_EQ(grid.unknown(i), !expected);
        occupied += expected;
      }
  EXPECT_EQ(occupied, 125);
  EXPECT_LT(calls, 4000);  // coarse-to-fine: far fewer queries than the 4000 voxels
  // rasterize ends with update_inflation: a face neighbour is inflated, a diagonal one is not.
  EXPECT_TRUE(grid.inflated(Vector3i(5, 12, 3)));
  EXPECT_FALSE(grid.inflated(Vector3i(5, 10, 3)));
}

}  // namespace
}  // namespace kestrel::mapping
