#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "kestrel/capture/depth_units.hpp"

namespace kestrel::capture {
namespace {

// TUM/Bonn: 5000 units per metre, so mm = raw / 5 rounded to the nearest millimetre.
TEST(DepthUnits, TumScaleKnownValues) {
  const DepthUnitConverter c(5000.0);
  EXPECT_EQ(c.to_mm(0), 0);        // no depth stays no depth
  EXPECT_EQ(c.to_mm(5000), 1000);  // 1 m, TUM's own example
  EXPECT_EQ(c.to_mm(10000), 2000); // 2 m, ditto
  EXPECT_EQ(c.to_mm(12345), 2469); // 2469.0 mm exactly
  EXPECT_EQ(c.to_mm(7), 1);        // 1.4 mm -> 1
  EXPECT_EQ(c.to_mm(8), 2);        // 1.6 mm -> 2
  EXPECT_EQ(c.to_mm(2), 0);        // 0.4 mm -> 0: nearer than any sensor, invalid
  EXPECT_EQ(c.to_mm(65535), 13107);  // 13.107 m, the farthest TUM can store
  EXPECT_FALSE(c.identity());
}

TEST(DepthUnits, MillimetresAreCopied) {
  const DepthUnitConverter c(1000.0);
  EXPECT_TRUE(c.identity());
  const std::vector<uint16_t> raw = {0, 1, 400, 65535};
  std::vector<uint16_t> mm(raw.size());
  EXPECT_EQ(c.convert(raw.data(), raw.size(), mm.data()), 0u);
  EXPECT_EQ(mm, raw);
}

// 500 per metre: 2 mm per unit; raw 40000 would be 80 m, beyond 16 bits of mm: 0 and counted.
TEST(DepthUnits, OutOfRangeBecomesInvalidAndIsCounted) {
  const DepthUnitConverter c(500.0);
  const std::vector<uint16_t> raw = {1, 32767, 32768, 40000, 0};
  std::vector<uint16_t> mm(raw.size());
  EXPECT_EQ(c.convert(raw.data(), raw.size(), mm.data()), 2u);
  EXPECT_EQ(mm, (std::vector<uint16_t>{2, 65534, 0, 0, 0}));
}

// Ties round half away from zero: 2000 per metre -> raw 3 is 1.5 mm -> 2.
TEST(DepthUnits, TiesRoundUp) {
  const DepthUnitConverter c(2000.0);
  EXPECT_EQ(c.to_mm(3), 2);
  EXPECT_EQ(c.to_mm(5), 3);
}

TEST(DepthUnits, RejectsNonPositiveScale) {
  EXPECT_THROW(DepthUnitConverter(0.0), std::invalid_argument);
  EXPECT_THROW(DepthUnitConverter(-5000.0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::capture
