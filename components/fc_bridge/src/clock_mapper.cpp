#include "kestrel/fc/clock_mapper.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::fc {

void ClockMapperConfig::validate() const {
  if (!(max_drift >= 0.0 && max_drift <= 0.01)) throw std::invalid_argument("clock mapper: max_drift must be in [0, 0.01]");
  if (!(reset_threshold_s > 0.0 && std::isfinite(reset_threshold_s)))
    throw std::invalid_argument("clock mapper: reset_threshold_s must be positive");
}

ClockMapper::ClockMapper(ClockMapperConfig config) : config_(config) { config_.validate(); }

double ClockMapper::map(double t_fc_s, double t_received_s) {
  const double sample = t_received_s - t_fc_s;
  // Back by more than a second on the FC's clock: it rebooted (small steps back are reordering).
  const bool rebooted = initialised_ && t_fc_s < last_fc_s_ - 1.0;
  if (!initialised_ || rebooted) {
    if (initialised_) ++resets_;
    initialised_ = true;
    offset_s_ = sample;
  } else {
    const double allowed = offset_s_ + config_.max_drift * std::max(0.0, t_received_s - last_update_s_);
    if (sample > offset_s_ + config_.reset_threshold_s) {
      ++resets_;
      offset_s_ = sample;
    } else {
      offset_s_ = std::min(sample, allowed);
    }
  }
  last_update_s_ = t_received_s;
  last_fc_s_ = t_fc_s;
  return t_fc_s + offset_s_;
}

}  // namespace kestrel::fc
