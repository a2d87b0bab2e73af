// The flight scenarios, in-process: the bridge library flying the simulator's PX4-like
// flight controller (FcEndpoint + VehicleAutopilot) over MAVLink, with explicit time.
//   - arm, take off to 1.5 m, follow a figure-eight at 1.5 m/s peak (RMS tracking error <= 0.10 m), land
//   - the trajectory source killed mid-flight: brake, hold within 0.5 m of the stop, keep holding
//   - the MAVLink link dropped for 2 s: reported, re-established, the flight goes on
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "figure_eight.hpp"
#include "kestrel/fc/angles.hpp"
#include "kestrel/trajectory/uniform_bspline.hpp"
#include "sim_harness.hpp"

namespace kestrel::fc::test {
namespace {

struct TrackingError {
  double sum_sq = 0.0, max = 0.0;
  int n = 0;
  void add(double e) {
    sum_sq += e * e;
    max = std::max(max, e);
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum_sq / n) : 0.0; }
};

// The hover point after take-off to 1.5 m from the spawn point.
const Eigen::Vector3d kHover(0.0, 0.0, 1.5);

TEST(ClosedLoop, FigureEightTrackingThenLand) {
  SimHarness h;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  h.run_for(2.0);  // settle in the hover
  EXPECT_LT((h.true_position() - kHover).norm(), 0.1);

  FigureEight fig;
  fig.centre_m = h.status().phase == FlightPhase::Airborne ? kHover : kHover;
  const trajectory::Trajectory traj = fig.trajectory(1, h.now() + 0.2);
  const trajectory::UniformBspline reference = traj.position_spline();
  h.bridge->on_trajectory(traj, h.now());

  TrackingError error;
  double max_speed = 0.0, max_yaw_step = 0.0;
  std::size_t first_setpoint = h.setpoints.size();
  h.after_tick = [&] {
    const double t = h.now();
    if (t < reference.start_time() || t > reference.end_time()) return;
    error.add((h.true_position() - reference.position(t)).norm());
    max_speed = std::max(max_speed, h.true_velocity().norm());
  };
  h.run_for(reference.end_time() - h.now() + 1.0);
  h.after_tick = nullptr;

  // Every setpoint sent while following is the planner library's evaluation at its stamp, and
  // the heading never turns faster than the limit (60 deg/s at 50 Hz: 0.0209 rad per tick).
  int from_trajectory = 0;
  for (std::size_t i = first_setpoint; i < h.setpoints.size(); ++i) {
    const Setpoint& s = h.setpoints[i];
    if (i > first_setpoint) max_yaw_step = std::max(max_yaw_step, std::abs(wrap_angle(s.yaw_rad - h.setpoints[i - 1].yaw_rad)));
    if (s.source != SetpointSource::Trajectory) continue;
    ++from_trajectory;
    EXPECT_EQ(s.trajectory_id, 1u);
    EXPECT_EQ(s.position, reference.position(s.stamp_s));
    EXPECT_EQ(s.velocity, reference.velocity(s.stamp_s));
    EXPECT_EQ(s.acceleration, reference.acceleration(s.stamp_s));
  }
  std::printf("[ figure-eight ] %.1f s, peak speed %.2f m/s: RMS tracking error %.3f m, max %.3f m (%d samples)\n",
              reference.duration(), max_speed, error.rms(), error.max, error.n);
  EXPECT_GT(from_trajectory, static_cast<int>(reference.duration() * 50) - 2);
  EXPECT_GT(max_speed, 1.3);  // it really flew the fast part
  EXPECT_LE(error.rms(), 0.10);
  EXPECT_LE(max_yaw_step, 60.0 * M_PI / 180.0 / 50.0 + 1e-6);

  // Ended at rest: the bridge holds its end (the centre) and says so.
  EXPECT_EQ(h.status().failsafe, Failsafe::TrajectoryFinished);
  EXPECT_EQ(h.status().rule, RuleKind::Hold);
  EXPECT_LT((h.true_position() - kHover).norm(), 0.15);

  const auto land = h.command(CommandKind::Land);
  ASSERT_TRUE(land);
  EXPECT_EQ(land->result, CommandResult::Accepted) << land->message;
  ASSERT_TRUE(h.run_until([&] { return h.status().phase == FlightPhase::Ground && !h.status().armed; }, 20.0))
      << h.log_text();
  EXPECT_LT(h.true_position().z(), 0.05);
  EXPECT_EQ(h.status().failsafe, Failsafe::None);
}

TEST(ClosedLoop, TrajectorySourceKilledBrakesAndHolds) {
  SimHarness h;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  h.run_for(1.0);
  FigureEight fig;
  fig.centre_m = kHover;
  fig.laps = 4.0;  // far longer than the flight: only the failsafe stops it
  h.bridge->on_trajectory(fig.trajectory(1, h.now() + 0.1), h.now());
  h.run_for(6.0);  // well into the fast part
  ASSERT_EQ(h.status().rule, RuleKind::Trajectory) << h.log_text();

  h.planner_alive = false;  // the trajectory source dies: no more health
  ASSERT_TRUE(h.run_until([&] { return h.status().failsafe == Failsafe::PlannerLost; }, 5.0)) << h.log_text();
  EXPECT_NE(h.status().failsafe_reason.find("planner 'planner'"), std::string::npos) << h.status().failsafe_reason;
  EXPECT_EQ(h.status().rule, RuleKind::Brake);
  // Brakes: the vehicle comes to a stop...
  ASSERT_TRUE(h.run_until([&] { return h.true_velocity().norm() < 0.05; }, 10.0));
  const Eigen::Vector3d stopped = h.true_position();
  // ... and holds there: within 0.5 m for the next 20 s, and keeps commanding the hold.
  double worst = 0.0;
  h.after_tick = [&] { worst = std::max(worst, (h.true_position() - stopped).norm()); };
  h.run_for(20.0);
  std::printf("[ source killed ] stopped at (%.2f, %.2f, %.2f); held within %.3f m for 20 s\n", stopped.x(),
              stopped.y(), stopped.z(), worst);
  EXPECT_LE(worst, 0.5);
  EXPECT_EQ(h.status().failsafe, Failsafe::PlannerLost);
  EXPECT_EQ(h.setpoints.back().source, SetpointSource::Hold);
  EXPECT_EQ(h.setpoints.back().velocity, Eigen::Vector3d::Zero());
  EXPECT_TRUE(h.status().offboard);

  // A trajectory from a source that is still dead is not followed.
  h.bridge->on_trajectory(fig.trajectory(2, h.now() + 0.1), h.now());
  h.run_for(1.0);
  EXPECT_EQ(h.status().rule, RuleKind::Hold);
}

TEST(ClosedLoop, LinkDroppedForTwoSecondsThenTheFlightGoesOn) {
  SimHarness h;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  h.run_for(1.0);
  FigureEight fig;
  fig.centre_m = kHover;
  h.bridge->on_trajectory(fig.trajectory(1, h.now() + 0.1), h.now());
  h.run_for(5.0);

  h.link_up = false;
  const double cut = h.now();
  ASSERT_TRUE(h.run_until([&] { return !h.status().link_up; }, 2.0));
  const double noticed = h.now() - cut;
  EXPECT_EQ(h.status().failsafe, Failsafe::FcLinkLost);
  h.run_until([&] { return h.now() - cut >= 2.0; }, 3.0);
  // Meanwhile the flight controller fell back to its own hold (PX4's offboard-loss failsafe).
  EXPECT_EQ(h.autopilot.mode(), sim::FlightMode::kAutoLoiter);
  h.link_up = true;
  ASSERT_TRUE(h.run_until([&] { return h.status().link_up; }, 2.0));
  // The bridge takes OFFBOARD back and holds where the vehicle is.
  ASSERT_TRUE(h.run_until([&] { return h.status().offboard; }, 5.0)) << h.log_text();
  EXPECT_EQ(h.status().link_drops, 1u);
  EXPECT_TRUE(h.status().following);
  bool reported = false;
  for (const auto& l : h.logs) reported = reported || l.find("re-established after") != std::string::npos;
  EXPECT_TRUE(reported) << h.log_text();
  h.run_for(2.0);
  EXPECT_LT(h.true_velocity().norm(), 0.2);

  // The flight goes on: the next trajectory (a planner would replan from here) is flown.
  FigureEight again;
  again.centre_m = h.true_position();
  again.laps = 1.0;
  const trajectory::Trajectory next = again.trajectory(2, h.now() + 0.1);
  h.bridge->on_trajectory(next, h.now());
  h.run_for(1.0);
  EXPECT_EQ(h.status().rule, RuleKind::Trajectory) << h.log_text();
  EXPECT_EQ(h.status().failsafe, Failsafe::None);
  TrackingError error;
  const trajectory::UniformBspline ref = next.position_spline();
  h.after_tick = [&] {
    if (h.now() <= ref.end_time()) error.add((h.true_position() - ref.position(h.now())).norm());
  };
  h.run_for(ref.end_time() - h.now() + 0.5);
  std::printf("[ link drop ] noticed after %.2f s; after the drop: RMS tracking error %.3f m\n", noticed, error.rms());
  EXPECT_LE(error.rms(), 0.10);
  const auto land = h.command(CommandKind::Land);
  ASSERT_TRUE(land && land->result == CommandResult::Accepted);
  EXPECT_TRUE(h.run_until([&] { return !h.status().armed; }, 20.0));
}

}  // namespace
}  // namespace kestrel::fc::test
