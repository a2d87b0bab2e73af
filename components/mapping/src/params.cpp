// Validation of the small settings structs.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "kestrel/mapping/map_types.hpp"
#include "kestrel/mapping/occupancy_model.hpp"

namespace kestrel::mapping {
namespace {
[[noreturn]] void fail(const char* field, double value, const char* rule) {
  std::ostringstream os;
  os << field << " = " << value << ": " << rule;
  throw std::invalid_argument(os.str());
}
bool in_open_unit(double p) { return std::isfinite(p) && p > 0.0 && p < 1.0; }
}  // namespace

void OccupancyParams::validate() const {
  if (!in_open_unit(prob_hit) || prob_hit <= 0.5) fail("occupancy.prob_hit", prob_hit, "must be in (0.5, 1)");
  if (!in_open_unit(prob_miss) || prob_miss >= 0.5) fail("occupancy.prob_miss", prob_miss, "must be in (0, 0.5)");
  if (!in_open_unit(clamp_min)) fail("occupancy.clamp_min", clamp_min, "must be in (0, 1)");
  if (!in_open_unit(clamp_max)) fail("occupancy.clamp_max", clamp_max, "must be in (0, 1)");
  if (!in_open_unit(occupied_threshold) || occupied_threshold <= clamp_min || occupied_threshold >= clamp_max) {
    fail("occupancy.occupied_threshold", occupied_threshold, "must be in (clamp_min, clamp_max)");
  }
}

void RefreeConfig::validate() const {
  if (!(std::isfinite(max_half_extent_m) && max_half_extent_m > 0.0)) {
    fail("refree.max_half_extent_m", max_half_extent_m, "must be positive and finite");
  }
}

}  // namespace kestrel::mapping
