// Device frame times -> system-clock stamps of the middle of the exposure (DESIGN.md §4: stamps
// come from the system clock; perception interpolates odometry at them, so an error here is a
// pose error of speed x error: 3 m/s x 10 ms = 3 cm).
//
// librealsense reports a frame time in ms in one of three domains:
//   global:   the device clock mapped by librealsense onto the host's system clock
//             (std::chrono::system_clock; it measures the offset continuously) -> used as is;
//   hardware: the device clock (µs counter, no relation to the host) -> mapped here with the
//             smallest (arrival - device) offset of the last window_s: transport delay only ever
//             adds to arrival, so the minimum tracks the true offset plus the fastest transfer;
//   system:   the host's arrival time (no UVC metadata: the kernel lacks Intel's patches).
// The frame time is when readout starts; with the SENSOR_TIMESTAMP and FRAME_TIMESTAMP metadata
// the middle of the exposure is (frame - sensor) µs earlier, and is subtracted when known.
// Not thread safe: one instance per stream.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

namespace kestrel::capture {

enum class DeviceTimeDomain { kGlobal, kHardware, kSystem };

class FrameClock {
 public:
  explicit FrameClock(double window_s = 2.0);

  // device_ms: the frame's timestamp in its domain; arrival_ns: system clock when it arrived;
  // readout_after_exposure_us: FRAME_TIMESTAMP - SENSOR_TIMESTAMP metadata, if both are there.
  int64_t stamp_ns(DeviceTimeDomain domain, double device_ms, int64_t arrival_ns,
                   std::optional<double> readout_after_exposure_us);
  // Hardware-clock resets seen (the counter went back: device reset or reconnect).
  uint64_t resets() const { return resets_; }
  void reset();

 private:
  int64_t hardware_to_system(int64_t device_ns, int64_t arrival_ns);
  int64_t window_ns_;
  std::deque<std::pair<int64_t, int64_t>> offsets_;  // (arrival_ns, arrival - device) increasing minima
  int64_t last_device_ns_ = 0;
  bool have_last_ = false;
  uint64_t resets_ = 0;
};

}  // namespace kestrel::capture
