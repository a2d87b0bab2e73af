// Raw 16-bit depth in a sensor's or a dataset's units -> Kestrel's millimetres (DESIGN.md §4).
// TUM RGB-D and Bonn store 5000 units per metre; a D455 reports its depth scale (metres per
// unit, 0.001 by default) and Kestrel's own recordings are already millimetres (1000 per metre).
//
// mm = round(raw * 1000 / units_per_metre), half away from zero; 0 stays 0 (invalid); a value
// beyond 65535 mm cannot be represented and becomes 0, counted as out of range. One table of
// 65536 entries is built once, so a frame costs one lookup per pixel. Thread safe after construction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace kestrel::capture {

class DepthUnitConverter {
 public:
  // units_per_metre > 0 and finite, else std::invalid_argument.
  explicit DepthUnitConverter(double units_per_metre);

  double units_per_metre() const { return units_per_metre_; }
  bool identity() const { return identity_; }  // 1000 per metre: a copy
  uint16_t to_mm(uint16_t raw) const { return table_[raw]; }

  // Converts n pixels; returns how many nonzero raw values were out of range (set to 0).
  std::size_t convert(const uint16_t* raw, std::size_t n, uint16_t* mm) const;

 private:
  double units_per_metre_;
  bool identity_;
  std::vector<uint16_t> table_;
  std::vector<uint8_t> out_of_range_;  // 1 where a nonzero raw value maps beyond 65535 mm
};

}  // namespace kestrel::capture
