#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/capture/frame_clock.hpp"

namespace kestrel::capture {
namespace {

constexpr int64_t kT0 = 1'700'000'000'000'000'000LL;  // a system-clock instant, ns

// Global time is already the system clock: only the exposure offset is taken off.
TEST(FrameClock, GlobalTimeIsUsedAsIsMinusTheReadoutDelay) {
  FrameClock c;
  const double global_ms = 1'700'000'000'000.25;  // ms since the epoch (librealsense's unit)
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kGlobal, global_ms, kT0 + 5'000'000, std::nullopt), 1'700'000'000'000'250'000LL);
  // FRAME_TIMESTAMP - SENSOR_TIMESTAMP = 4250 us: the middle of the exposure was 4.25 ms before readout.
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kGlobal, global_ms, kT0, 4250.0), 1'700'000'000'000'250'000LL - 4'250'000);
  // Implausible metadata (negative, over a second) is ignored.
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kGlobal, global_ms, kT0, -3.0), 1'700'000'000'000'250'000LL);
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kGlobal, global_ms, kT0, 2e6), 1'700'000'000'000'250'000LL);
}

// Hardware clock: the offset is the smallest (arrival - device) of the window. Transfer delays of
// 3, 1, 2 ms on a 30 Hz stream: after the 1 ms frame, every stamp is device + offset + 1 ms.
TEST(FrameClock, HardwareClockMapsWithTheWindowedMinimumDelay) {
  FrameClock c(2.0);
  const int64_t offset = kT0 - 5'000'000'000LL;  // system = device + offset (device counts from 5 s)
  auto device_ms = [](int i) { return 5000.0 + i * 33.0; };
  auto arrival = [&](int i, int64_t delay_ns) { return offset + std::llround(device_ms(i) * 1e6) + delay_ns; };
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kHardware, device_ms(0), arrival(0, 3'000'000), std::nullopt),
            offset + 5'000'000'000LL + 3'000'000);  // only one sample: its own delay
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kHardware, device_ms(1), arrival(1, 1'000'000), std::nullopt),
            offset + 5'033'000'000LL + 1'000'000);
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kHardware, device_ms(2), arrival(2, 2'000'000), std::nullopt),
            offset + 5'066'000'000LL + 1'000'000);  // a slower transfer does not move the stamp
  // Two seconds later (window passed) with 2 ms delays: the 1 ms minimum has left the window.
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kHardware, device_ms(70), arrival(70, 2'000'000), std::nullopt),
            offset + 7'310'000'000LL + 2'000'000);
  EXPECT_EQ(c.resets(), 0u);
  // The device clock starts again (reset, reconnect): counted, mapping starts afresh.
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kHardware, 10.0, kT0 + 9'000'000'000LL, std::nullopt), kT0 + 9'000'000'000LL);
  EXPECT_EQ(c.resets(), 1u);
}

TEST(FrameClock, SystemTimeIsArrivalTime) {
  FrameClock c;
  EXPECT_EQ(c.stamp_ns(DeviceTimeDomain::kSystem, 1'700'000'000'123.0, kT0, std::nullopt), 1'700'000'000'123'000'000LL);
}

}  // namespace
}  // namespace kestrel::capture
