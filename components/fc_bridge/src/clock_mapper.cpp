#include "kestrel/fc/clock_mapper.hpp"

#include <cmath>
#include <stdexcept>

namespace kestrel::fc {

void ClockMapperConfig::validate() const {
  if (!(window_s > 0.0 && window_s <= 600.0)) throw std::invalid_argument("clock mapper: window_s must be in (0, 600]");
  if (!(reset_threshold_s > 0.0 && std::isfinite(reset_threshold_s)))
    throw std::invalid_argument("clock mapper: reset_threshold_s must be positive");
}

ClockMapper::ClockMapper(ClockMapperConfig config) : config_(config) { config_.validate(); }

double ClockMapper::map(double t_fc_s, double t_received_s) {
  const double sample = t_received_s - t_fc_s;
  // Back by more than a second on the FC's clock: it rebooted (small steps back are reordering).
  const bool rebooted = !window_.empty() && t_fc_s < last_fc_s_ - 1.0;
  const bool jumped = !window_.empty() && sample > window_.front().second + config_.reset_threshold_s;
  if (rebooted || jumped) {
    ++resets_;
    window_.clear();
  }
  last_fc_s_ = t_fc_s;
  // Sliding-window minimum: drop the samples this one makes irrelevant, then the ones too old.
  while (!window_.empty() && window_.back().second >= sample) window_.pop_back();
  window_.emplace_back(t_received_s, sample);
  while (window_.front().first < t_received_s - config_.window_s) window_.pop_front();
  return t_fc_s + window_.front().second;
}

}  // namespace kestrel::fc
