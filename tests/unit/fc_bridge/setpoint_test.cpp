// A setpoint (ENU) as SET_POSITION_TARGET_LOCAL_NED (NED), with values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/fc/setpoint.hpp"
#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {
namespace {

namespace ml = kestrel::mavlink;

TEST(Setpoint, ToMavlinkNed) {
  Setpoint s;
  s.position = {2.0, 1.0, 1.5};        // 2 m east, 1 m north, 1.5 m up
  s.velocity = {1.0, 0.0, 0.5};        // east, climbing
  s.acceleration = {0.0, -0.3, 0.0};   // toward the south
  s.yaw_rad = 0.0;                     // facing east
  s.yaw_rate_radps = 0.2;              // turning left (counter-clockwise)
  SetpointTarget target{1, 1, true};
  const ml::SetPositionTargetLocalNed m = to_mavlink(s, 1234, target);
  EXPECT_EQ(m.time_boot_ms, 1234u);
  EXPECT_FLOAT_EQ(m.x, 1.0F);
  EXPECT_FLOAT_EQ(m.y, 2.0F);
  EXPECT_FLOAT_EQ(m.z, -1.5F);
  EXPECT_FLOAT_EQ(m.vx, 0.0F);
  EXPECT_FLOAT_EQ(m.vy, 1.0F);
  EXPECT_FLOAT_EQ(m.vz, -0.5F);
  EXPECT_FLOAT_EQ(m.afx, -0.3F);
  EXPECT_FLOAT_EQ(m.afy, 0.0F);
  EXPECT_FLOAT_EQ(m.yaw, static_cast<float>(M_PI_2));  // east is NED yaw +90 deg
  EXPECT_FLOAT_EQ(m.yaw_rate, -0.2F);                  // counter-clockwise is negative in NED
  EXPECT_EQ(m.type_mask, 0);                           // nothing ignored: p, v, a, yaw, yaw rate
  EXPECT_EQ(m.coordinate_frame, ml::mav_frame::kLocalNed);
  EXPECT_EQ(m.target_system, 1);
  EXPECT_EQ(m.target_component, 1);
  target.send_yaw_rate = false;
  EXPECT_EQ(to_mavlink(s, 0, target).type_mask, ml::position_target_typemask::kYawRateIgnore);
}

}  // namespace
}  // namespace kestrel::fc
