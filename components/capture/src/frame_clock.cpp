#include "kestrel/capture/frame_clock.hpp"

#include <cmath>

namespace kestrel::capture {

FrameClock::FrameClock(double window_s) : window_ns_(std::llround(window_s * 1e9)) {}

void FrameClock::reset() {
  offsets_.clear();
  have_last_ = false;
}

int64_t FrameClock::hardware_to_system(int64_t device_ns, int64_t arrival_ns) {
  if (have_last_ && device_ns < last_device_ns_) {  // the counter started again
    ++resets_;
    offsets_.clear();
  }
  have_last_ = true;
  last_device_ns_ = device_ns;
  const int64_t offset = arrival_ns - device_ns;
  // A monotonic deque: front is the minimum of the window.
  while (!offsets_.empty() && offsets_.back().second >= offset) offsets_.pop_back();
  offsets_.emplace_back(arrival_ns, offset);
  while (offsets_.front().first < arrival_ns - window_ns_) offsets_.pop_front();
  return device_ns + offsets_.front().second;
}

int64_t FrameClock::stamp_ns(DeviceTimeDomain domain, double device_ms, int64_t arrival_ns,
                             std::optional<double> readout_after_exposure_us) {
  // Whole milliseconds and the fraction apart: ms since the epoch times 1e6 exceeds a double's 53
  // bits, and the product would be rounded to 256 ns.
  const double whole_ms = std::floor(device_ms);
  const int64_t device_ns = static_cast<int64_t>(whole_ms) * 1'000'000 + std::llround((device_ms - whole_ms) * 1e6);
  int64_t readout_ns = 0;
  switch (domain) {
    case DeviceTimeDomain::kGlobal:
    case DeviceTimeDomain::kSystem:
      readout_ns = device_ns;
      break;
    case DeviceTimeDomain::kHardware:
      readout_ns = hardware_to_system(device_ns, arrival_ns);
      break;
  }
  // Only a plausible exposure offset (0..1 s) is used; metadata from a glitching device is ignored.
  if (readout_after_exposure_us && *readout_after_exposure_us >= 0.0 && *readout_after_exposure_us < 1e6) {
    readout_ns -= std::llround(*readout_after_exposure_us * 1e3);
  }
  return readout_ns;
}

}  // namespace kestrel::capture
