#include "kestrel/fc/odometry_converter.hpp"

#include <cmath>
#include <stdexcept>

#include "kestrel/sim/fc_endpoint_frames.hpp"
#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {
namespace {

using sim::frames::enu_from_ned;
using sim::frames::flu_from_frd;
using sim::frames::q_enu_flu_from_ned_frd;

namespace frame = mavlink::mav_frame;

bool finite(float v) { return std::isfinite(v); }

// A quaternion from MAVLink (w, x, y, z), or nullopt when it is not near unit norm.
std::optional<Eigen::Quaterniond> unit_quaternion(double w, double x, double y, double z) {
  Eigen::Quaterniond q(w, x, y, z);
  const double n = q.norm();
  if (!(std::abs(n - 1.0) <= 0.1)) return std::nullopt;
  return q.normalized();
}

}  // namespace

void OdometryConverterConfig::validate() const {
  if (!(odometry_absent_after_s > 0.0 && odometry_absent_after_s < 60.0))
    throw std::invalid_argument("odometry: odometry_absent_after_s must be in (0, 60)");
  if (!(max_attitude_age_s > 0.0 && max_attitude_age_s < 10.0))
    throw std::invalid_argument("odometry: max_attitude_age_s must be in (0, 10)");
}

OdometryConverter::OdometryConverter(OdometryConverterConfig config, ClockMapperConfig clock)
    : config_(config), clock_(clock) {
  config_.validate();
}

std::optional<VehicleOdometry> OdometryConverter::on_odometry(const mavlink::Odometry& m, double t_received_s) {
  ++counters_.odometry_messages;
  const bool local_frame = m.frame_id == frame::kLocalNed || m.frame_id == frame::kLocalFrd;
  const bool body_velocity = m.child_frame_id == frame::kBodyFrd || m.child_frame_id == frame::kBodyNed;
  const bool local_velocity = m.child_frame_id == frame::kLocalNed || m.child_frame_id == frame::kLocalFrd;
  if (!local_frame || !(body_velocity || local_velocity)) {
    ++counters_.rejected_frame;
    return std::nullopt;
  }
  const float values[] = {m.x, m.y, m.z, m.q[0], m.q[1], m.q[2], m.q[3], m.vx, m.vy, m.vz,
                          m.rollspeed, m.pitchspeed, m.yawspeed};
  for (float v : values)
    if (!finite(v)) {
      ++counters_.rejected_non_finite;
      return std::nullopt;
    }
  const auto q_ned_frd = unit_quaternion(m.q[0], m.q[1], m.q[2], m.q[3]);
  if (!q_ned_frd) {
    ++counters_.rejected_quaternion;
    return std::nullopt;
  }
  if (have_reset_counter_ && m.reset_counter != reset_counter_) ++counters_.estimator_resets;
  have_reset_counter_ = true;
  reset_counter_ = m.reset_counter;
  last_odometry_received_s_ = t_received_s;

  VehicleOdometry out;
  out.stamp_s = clock_.map(1e-6 * static_cast<double>(m.time_usec), t_received_s);
  out.position_enu = enu_from_ned(Eigen::Vector3d(m.x, m.y, m.z));
  out.q_enu_flu = q_enu_flu_from_ned_frd(*q_ned_frd);
  const Eigen::Vector3d v(m.vx, m.vy, m.vz);
  if (body_velocity) {
    out.velocity_flu = flu_from_frd(v);
    out.velocity_enu = out.q_enu_flu * out.velocity_flu;
  } else {
    out.velocity_enu = enu_from_ned(v);
    out.velocity_flu = out.q_enu_flu.conjugate() * out.velocity_enu;
  }
  out.angular_velocity_flu = flu_from_frd(Eigen::Vector3d(m.rollspeed, m.pitchspeed, m.yawspeed));
  out.from_odometry_message = true;
  out.reset_counter = m.reset_counter;
  ++counters_.samples;
  return out;
}

void OdometryConverter::on_attitude(const mavlink::AttitudeQuaternion& m, double /*t_received_s*/) {
  ++counters_.attitude_messages;
  const float values[] = {m.q1, m.q2, m.q3, m.q4, m.rollspeed, m.pitchspeed, m.yawspeed};
  for (float v : values)
    if (!finite(v)) {
      ++counters_.rejected_non_finite;
      return;
    }
  if (!unit_quaternion(m.q1, m.q2, m.q3, m.q4)) {
    ++counters_.rejected_quaternion;
    return;
  }
  attitude_ = m;
}

std::optional<VehicleOdometry> OdometryConverter::on_local_position(const mavlink::LocalPositionNed& m,
                                                                    double t_received_s) {
  ++counters_.local_position_messages;
  if (t_received_s - last_odometry_received_s_ < config_.odometry_absent_after_s) return std::nullopt;
  const float values[] = {m.x, m.y, m.z, m.vx, m.vy, m.vz};
  for (float v : values)
    if (!finite(v)) {
      ++counters_.rejected_non_finite;
      return std::nullopt;
    }
  // Both carry time_boot_ms: the attitude must be close in the FC's own clock (either side).
  const double age_s = attitude_ ? 1e-3 * std::abs(static_cast<double>(m.time_boot_ms) -
                                                    static_cast<double>(attitude_->time_boot_ms))
                                 : 1e18;
  if (!(age_s <= config_.max_attitude_age_s)) {
    ++counters_.no_attitude;
    return std::nullopt;
  }
  VehicleOdometry out;
  out.stamp_s = clock_.map(1e-3 * static_cast<double>(m.time_boot_ms), t_received_s);
  out.position_enu = enu_from_ned(Eigen::Vector3d(m.x, m.y, m.z));
  out.q_enu_flu = q_enu_flu_from_ned_frd(*unit_quaternion(attitude_->q1, attitude_->q2, attitude_->q3, attitude_->q4));
  out.velocity_enu = enu_from_ned(Eigen::Vector3d(m.vx, m.vy, m.vz));
  out.velocity_flu = out.q_enu_flu.conjugate() * out.velocity_enu;
  out.angular_velocity_flu =
      flu_from_frd(Eigen::Vector3d(attitude_->rollspeed, attitude_->pitchspeed, attitude_->yawspeed));
  out.from_odometry_message = false;
  ++counters_.samples;
  return out;
}

}  // namespace kestrel::fc
