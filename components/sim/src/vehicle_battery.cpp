#include "kestrel/sim/vehicle_battery.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vehicle_param_ranges.hpp"

namespace kestrel::sim {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("battery params: ") + field + " " + what);
}

}  // namespace

void BatteryParams::validate() const {
  namespace r = param_ranges;
  constexpr const char* kOwner = "battery params";
  r::check(kOwner, r::kCells, cells);
  r::check(kOwner, r::kCapacity, capacity_mah);
  r::check(kOwner, r::kCellFull, cell_full_v);
  r::check(kOwner, r::kCellEmpty, cell_empty_v);
  r::check(kOwner, r::kInternalResistance, internal_resistance_ohm);
  r::check(kOwner, r::kHoverCurrent, hover_current_a);
  r::check(kOwner, r::kIdleCurrent, idle_current_a);
  r::check(kOwner, r::kInitialRemaining, initial_remaining);
  r::check(kOwner, r::kLowRemaining, low_remaining);
  r::check(kOwner, r::kCriticalRemaining, critical_remaining);
  require(cell_empty_v < cell_full_v, "cell_empty_v", "must be below cell_full_v");
  require(critical_remaining < low_remaining, "critical_remaining", "must be below low_remaining");
}

Battery::Battery(const BatteryParams& params)
    : params_(params), remaining_(params.initial_remaining), current_a_(params.idle_current_a) {
  params_.validate();
}

void Battery::step(double dt_s, bool armed, double thrust_ratio) {
  const double ratio = std::isfinite(thrust_ratio) ? std::max(0.0, thrust_ratio) : 0.0;
  current_a_ = params_.idle_current_a + (armed ? params_.hover_current_a * std::pow(ratio, 1.5) : 0.0);
  const double used_mah = current_a_ * dt_s * (1000.0 / 3600.0);
  remaining_ = std::max(0.0, remaining_ - used_mah / params_.capacity_mah);
}

double Battery::voltage_v() const {
  const double cell_v = params_.cell_empty_v + (params_.cell_full_v - params_.cell_empty_v) * remaining_;
  return std::max(0.0, params_.cells * cell_v - current_a_ * params_.internal_resistance_ohm);
}

}  // namespace kestrel::sim
