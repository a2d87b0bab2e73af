#include "planner_messages.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "kestrel/runtime/convert.hpp"
#include "kestrel/trajectory/trajectory_msg.hpp"

namespace kestrel::planning::msgs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool world_frame(const std::string& frame) { return frame.empty() || frame == kWorldFrame; }

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

std::string frame_refusal(const char* what, const std::string& frame) {
  return std::string(what) + ": frame '" + frame + "' is not '" + kWorldFrame + "'";
}

}  // namespace

std::string from_msg(const nav_msgs::msg::Odometry& msg, Odometry* out) {
  if (!world_frame(msg.header().frame_id())) return frame_refusal("vehicle/odometry", msg.header().frame_id());
  const Eigen::Vector3d p = runtime::from_msg(msg.pose().pose().position());
  const Eigen::Quaterniond q = runtime::from_msg(msg.pose().pose().orientation());
  const Eigen::Vector3d v_body = runtime::from_msg(msg.twist().twist().linear());
  if (!finite(p)) return "vehicle/odometry: non-finite position";
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 0.1)
    return "vehicle/odometry: orientation is not a unit quaternion";
  if (!finite(v_body)) return "vehicle/odometry: non-finite velocity";
  const Eigen::Matrix3d R_world_body = q.normalized().toRotationMatrix();
  out->stamp_s = runtime::to_seconds(msg.header().stamp());
  out->position = p;
  out->velocity = R_world_body * v_body;  // the twist is in base_link (nav_msgs convention)
  const Eigen::Vector3d forward = R_world_body.col(0);
  out->yaw_rad = std::atan2(forward.y(), forward.x());
  return "";
}

std::string from_msg(const kestrel_msgs::msg::LocalMap& msg, std::size_t max_voxels,
                     std::shared_ptr<const mapping::LocalGrid>* grid, double* stamp_s) {
  if (!world_frame(msg.header().frame_id())) return frame_refusal("map/local", msg.header().frame_id());
  const Eigen::Vector3d origin = runtime::from_msg(msg.origin());
  const double resolution = msg.resolution_m();
  const double inflation = msg.inflation_m();
  if (!finite(origin)) return "map/local: non-finite origin";
  if (!(std::isfinite(resolution) && resolution > 0.0)) return "map/local: resolution must be positive";
  if (!(std::isfinite(inflation) && inflation >= 0.0)) return "map/local: inflation must be >= 0";
  const uint64_t nx = msg.size_x(), ny = msg.size_y(), nz = msg.size_z();
  if (nx == 0 || ny == 0 || nz == 0) return "map/local: empty grid (a size is 0)";
  // Each factor fits 32 bits, so the products below cannot overflow 64 bits before the check.
  if (nx * ny > max_voxels || nx * ny * nz > max_voxels) {
    std::ostringstream os;
    os << "map/local: " << nx << " x " << ny << " x " << nz << " voxels exceed " << max_voxels;
    return os.str();
  }
  const std::size_t bytes = static_cast<std::size_t>((nx * ny * nz + 7) / 8);
  for (const auto* bits : {&msg.occupied(), &msg.inflated(), &msg.unknown()}) {
    if (bits->size() != bytes) {
      std::ostringstream os;
      os << "map/local: a bitset has " << bits->size() << " bytes, expected " << bytes << " for " << nx << " x " << ny
         << " x " << nz << " voxels";
      return os.str();
    }
  }
  try {
    *grid = std::make_shared<const mapping::LocalGrid>(mapping::LocalGrid::from_bits(
        origin, resolution, Eigen::Vector3i(static_cast<int>(nx), static_cast<int>(ny), static_cast<int>(nz)),
        inflation, msg.occupied(), msg.inflated(), msg.unknown()));
  } catch (const std::invalid_argument& e) {
    return std::string("map/local: ") + e.what();
  }
  *stamp_s = runtime::to_seconds(msg.header().stamp());
  return "";
}

std::string from_msg(const kestrel_msgs::msg::ObstacleArray& msg, double min_inflation_m, ObstacleList* out) {
  namespace C = kestrel_msgs::msg::Obstacle_Constants;
  if (!world_frame(msg.header().frame_id())) return frame_refusal("perception/obstacles", msg.header().frame_id());
  if (runtime::to_ns(msg.header().stamp()) == 0) return "perception/obstacles: zero stamp";
  out->stamp_s = runtime::to_seconds(msg.header().stamp());
  out->ellipsoids.clear();
  out->skipped_static = 0;
  out->ellipsoids.reserve(msg.obstacles().size());
  for (const auto& o : msg.obstacles()) {
    if (o.classification() == C::CLASS_STATIC) {
      ++out->skipped_static;
      continue;
    }
    MovingEllipsoid e;
    e.stamp = out->stamp_s;
    e.position = runtime::from_msg(o.position());
    e.velocity = runtime::from_msg(o.velocity());
    // The worst axis's 1-sigma; a covariance that is not finite or not positive says nothing.
    const auto& cv = o.velocity_covariance();
    const double var = std::max({cv[0], cv[4], cv[8]});
    e.velocity_sigma_mps = std::isfinite(cv[0]) && std::isfinite(cv[4]) && std::isfinite(cv[8]) && var > 0.0
                               ? std::sqrt(var) : 0.0;
    const double r = std::isfinite(o.inflation_m()) && o.inflation_m() > 0.0 ? o.inflation_m() : 0.0;
    e.semi_axes = runtime::from_msg(o.semi_axes()).array() + std::max(r, min_inflation_m);
    const Eigen::Quaterniond q = runtime::from_msg(o.orientation());
    const double n = q.norm();
    e.rotation = std::isfinite(n) && n > 1e-6 ? q.normalized().toRotationMatrix()
                                              : Eigen::Matrix3d::Constant(kNaN);  // repaired downstream
    out->ellipsoids.push_back(e);
  }
  return "";
}

std::string from_msg(const geometry_msgs::msg::PoseStamped& msg, Eigen::Vector3d* goal) {
  if (!world_frame(msg.header().frame_id())) return frame_refusal("planner/goal", msg.header().frame_id());
  *goal = runtime::from_msg(msg.pose().position());
  return "";
}

std::string from_msg(const kestrel_msgs::msg::PositionSetpoint& msg, Setpoint* out) {
  namespace C = kestrel_msgs::msg::PositionSetpoint_Constants;
  if (!world_frame(msg.header().frame_id())) return frame_refusal("vehicle/setpoint", msg.header().frame_id());
  if (msg.source() > C::SOURCE_LAND) return "vehicle/setpoint: unknown source " + std::to_string(msg.source());
  CommandedState& s = out->state;
  s.stamp_s = runtime::to_seconds(msg.header().stamp());
  s.position = runtime::from_msg(msg.position());
  s.velocity = runtime::from_msg(msg.velocity());
  s.acceleration = runtime::from_msg(msg.acceleration());
  s.yaw_rad = msg.yaw();
  s.yaw_rate_radps = msg.yaw_rate();
  s.from_planner = false;
  if (!finite(s.position) || !finite(s.velocity) || !finite(s.acceleration) || !std::isfinite(s.yaw_rad) ||
      !std::isfinite(s.yaw_rate_radps))
    return "vehicle/setpoint: non-finite value";
  out->trajectory_id = msg.trajectory_id();
  out->from_trajectory = msg.source() == C::SOURCE_TRAJECTORY;
  return "";
}

std::string from_msg(const kestrel_msgs::msg::VehicleStatus& msg, VehicleState* out) {
  namespace C = kestrel_msgs::msg::VehicleStatus_Constants;
  static_assert(static_cast<uint8_t>(FlightPhase::kGround) == C::PHASE_GROUND &&
                    static_cast<uint8_t>(FlightPhase::kTakingOff) == C::PHASE_TAKING_OFF &&
                    static_cast<uint8_t>(FlightPhase::kAirborne) == C::PHASE_AIRBORNE &&
                    static_cast<uint8_t>(FlightPhase::kLanding) == C::PHASE_LANDING,
                "FlightPhase must match VehicleStatus PHASE_*");
  if (msg.flight_phase() > C::PHASE_LANDING)
    return "vehicle/status: unknown flight phase " + std::to_string(msg.flight_phase());
  out->stamp_s = runtime::to_seconds(msg.header().stamp());
  out->armed = msg.armed();
  out->phase = static_cast<FlightPhase>(msg.flight_phase());
  return "";
}

void to_msg(const Trajectory& t, double obstacles_stamp_s, kestrel_msgs::msg::BsplineTrajectory* msg) {
  msg->header().stamp(obstacles_stamp_s > 0.0 ? runtime::to_time_msg(obstacles_stamp_s) : builtin_interfaces::msg::Time{});
  msg->header().frame_id(kWorldFrame);
  trajectory::to_msg(t, msg);
}

void to_msg(const PlannerStatusReport& s, double now_s, kestrel_msgs::msg::PlannerStatus* msg) {
  msg->header().stamp(runtime::to_time_msg(now_s));
  msg->header().frame_id(kWorldFrame);
  msg->state(static_cast<uint8_t>(s.state));
  msg->state_reason(s.state_reason);
  msg->goal(runtime::to_point(s.goal));
  msg->local_target(runtime::to_point(s.local_target));
  msg->trajectory_id(s.trajectory_id);
  msg->replans(s.replans);
  msg->failures(s.failures);
  msg->search_ms(s.search_ms);
  msg->optimize_ms(s.optimize_ms);
  msg->check_ms(s.check_ms);
  msg->total_ms(s.total_ms);
  msg->last_failure(s.last_failure);
}

}  // namespace kestrel::planning::msgs
