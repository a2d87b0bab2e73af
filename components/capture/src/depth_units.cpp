#include "kestrel/capture/depth_units.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace kestrel::capture {

DepthUnitConverter::DepthUnitConverter(double units_per_metre)
    : units_per_metre_(units_per_metre), identity_(units_per_metre == 1000.0), table_(65536), out_of_range_(65536, 0) {
  if (!(units_per_metre > 0.0) || !std::isfinite(units_per_metre)) {
    throw std::invalid_argument("depth units per metre must be positive and finite, got " +
                                std::to_string(units_per_metre));
  }
  const double mm_per_unit = 1000.0 / units_per_metre;
  for (uint32_t raw = 0; raw < 65536; ++raw) {
    const double mm = std::round(static_cast<double>(raw) * mm_per_unit);  // half away from zero
    if (mm > 65535.0) {
      table_[raw] = 0;
      out_of_range_[raw] = 1;
    } else {
      table_[raw] = static_cast<uint16_t>(mm);
    }
  }
}

std::size_t DepthUnitConverter::convert(const uint16_t* raw, std::size_t n, uint16_t* mm) const {
  if (identity_) {
    if (raw != mm) std::memcpy(mm, raw, n * sizeof(uint16_t));
    return 0;
  }
  std::size_t out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out += out_of_range_[raw[i]];
    mm[i] = table_[raw[i]];
  }
  return out;
}

}  // namespace kestrel::capture
