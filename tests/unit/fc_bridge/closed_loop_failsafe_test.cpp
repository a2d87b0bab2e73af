// Failsafes and bad input with the simulated flight controller in the loop: each failsafe seen
// from the vehicle's side (it stops, holds, lands), and every kind of bad input refused or
// skipped with a clear status while the vehicle is left holding.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "figure_eight.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "sim_harness.hpp"
#include "straight_line.hpp"

namespace kestrel::fc::test {
namespace {

const Eigen::Vector3d kHover(0.0, 0.0, 1.5);

std::uint32_t message_id_of(const std::vector<std::uint8_t>& datagram) {
  mavlink::Parser p;
  p.push(datagram.data(), datagram.size());
  p.end_of_datagram();
  mavlink::Frame f;
  return p.next(f) ? f.message_id : 0xFFFFFFFF;
}

bool logged(const SimHarness& h, const std::string& words) {
  for (const auto& l : h.logs)
    if (l.find(words) != std::string::npos) return true;
  return false;
}

TEST(ClosedLoopFailsafe, TrajectoryEndingInMotionBrakesToAHold) {
  SimHarness h;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  StraightLine line;
  line.from = kHover;
  line.end_at_rest = false;  // a receding-horizon piece: its successor never comes
  line.distance_m = 2.0;
  const auto t = line.trajectory(1, h.now() + 0.1);
  h.bridge->on_trajectory(t, h.now());
  ASSERT_TRUE(h.run_until([&] { return h.status().failsafe == Failsafe::TrajectoryStale; }, 10.0)) << h.log_text();
  // From the end state (x_end at 1 m/s) a 2 m/s^2 brake stops 0.25 m further.
  const trajectory::UniformBspline ref = t.position_spline();
  const double x_end = ref.position(ref.end_time()).x();
  EXPECT_NEAR(ref.velocity(ref.end_time()).x(), 1.0, 1e-6);
  ASSERT_TRUE(h.run_until([&] { return h.status().rule == RuleKind::Hold; }, 3.0));
  EXPECT_NEAR(h.setpoints.back().position.x(), x_end + 0.25, 1e-6);
  h.run_for(3.0);
  EXPECT_NEAR(h.true_position().x(), x_end + 0.25, 0.1);
  EXPECT_LT(h.true_velocity().norm(), 0.05);
}

TEST(ClosedLoopFailsafe, GeofenceStopsTheVehicleInside) {
  BridgeConfig c = sim_bridge_config();
  c.geofence.max_m.x() = 1.0;
  c.trajectory.max_acceleration_mps2 = 20.0;  // the line below stops abruptly at x = 0.95
  SimHarness h(c);
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  StraightLine line;
  line.from = kHover;
  line.speed_mps = 1.5;
  line.accel_mps2 = 3.0;
  line.distance_m = 0.95;  // inside the fence, but no vehicle stops at 1.5 m/s in 0.1 m
  h.bridge->on_trajectory(line.trajectory(1, h.now() + 0.1), h.now());
  double max_x = 0.0;
  h.after_tick = [&] { max_x = std::max(max_x, h.true_position().x()); };
  ASSERT_TRUE(h.run_until([&] { return h.status().failsafe == Failsafe::Geofence; }, 5.0)) << h.log_text();
  EXPECT_NE(h.status().failsafe_reason.find("would take the vehicle outside the geofence"), std::string::npos);
  h.run_for(4.0);
  EXPECT_LE(max_x, 1.05);  // braked before the fence (the stop point is predicted every tick)
  EXPECT_EQ(h.status().rule, RuleKind::Hold);
  EXPECT_LT(h.true_velocity().norm(), 0.05);
  // A trajectory that would cross the fence is refused outright.
  StraightLine out = line;
  out.from = h.true_position();
  out.distance_m = 3.0;
  h.bridge->on_trajectory(out.trajectory(2, h.now() + 0.1), h.now());
  EXPECT_NE(h.status().last_event.find("trajectory 2 refused (outside-fence)"), std::string::npos) << h.status().last_event;
}

TEST(ClosedLoopFailsafe, OdometryStaleStopsCommandingMotion) {
  SimHarness h;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  FigureEight fig;
  fig.centre_m = kHover;
  h.bridge->on_trajectory(fig.trajectory(1, h.now() + 0.1), h.now());
  h.run_for(5.0);
  bool drop_odometry = true;
  h.mangle_to_bridge = [&](std::vector<std::uint8_t>& d) {
    const std::uint32_t id = message_id_of(d);
    if (drop_odometry && (id == mavlink::Odometry::kMessageId || id == mavlink::LocalPositionNed::kMessageId)) d.clear();
  };
  ASSERT_TRUE(h.run_until([&] { return h.status().failsafe == Failsafe::OdometryStale; }, 1.0));
  EXPECT_TRUE(h.status().link_up);  // heartbeats still come: only odometry is missing
  EXPECT_EQ(h.status().rule, RuleKind::Brake);
  h.run_for(1.0);
  drop_odometry = false;
  h.run_for(2.0);
  EXPECT_EQ(h.status().failsafe, Failsafe::OdometryStale);  // still holding, reported as cleared
  EXPECT_NE(h.status().failsafe_reason.find("(cleared; holding until a new trajectory)"), std::string::npos);
  EXPECT_LT(h.true_velocity().norm(), 0.05);
  // A new trajectory ends the hold.
  FigureEight next = fig;
  next.centre_m = h.true_position();
  next.laps = 0.5;
  h.bridge->on_trajectory(next.trajectory(2, h.now() + 0.1), h.now());
  h.run_for(0.5);
  EXPECT_EQ(h.status().failsafe, Failsafe::None);
  EXPECT_EQ(h.status().trajectory_id, 2u);
}

TEST(ClosedLoopFailsafe, GroundLinkLostLands) {
  BridgeConfig c = sim_bridge_config();
  c.ground_link.source = GroundLinkSource::Health;
  c.ground_link.instance = "ground";
  c.ground_link.timeout_s = 3.0;
  c.ground_link.action = GroundLinkAction::Land;
  SimHarness h(c);
  h.ground_alive = true;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  h.run_for(2.0);
  EXPECT_EQ(h.status().failsafe, Failsafe::None);
  h.ground_alive = false;
  ASSERT_TRUE(h.run_until([&] { return h.status().failsafe == Failsafe::GroundLinkLost; }, 5.0));
  ASSERT_TRUE(h.run_until([&] { return h.status().phase == FlightPhase::Landing; }, 3.0)) << h.log_text();
  EXPECT_EQ(h.autopilot.mode(), sim::FlightMode::kAutoLand);
  EXPECT_TRUE(h.run_until([&] { return !h.status().armed; }, 20.0));
  EXPECT_LT(h.true_position().z(), 0.05);
}

TEST(ClosedLoopFailsafe, GroundLinkLostContinueKeepsFollowing) {
  BridgeConfig c = sim_bridge_config();
  c.ground_link.source = GroundLinkSource::Health;
  c.ground_link.action = GroundLinkAction::Continue;
  c.ground_link.timeout_s = 1.5;
  SimHarness h(c);
  h.ground_alive = true;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  FigureEight fig;
  fig.centre_m = kHover;
  fig.laps = 1.0;
  h.bridge->on_trajectory(fig.trajectory(1, h.now() + 0.1), h.now());
  h.run_for(2.0);
  h.ground_alive = false;
  ASSERT_TRUE(h.run_until([&] { return h.status().failsafe == Failsafe::GroundLinkLost; }, 4.0));
  EXPECT_EQ(h.status().rule, RuleKind::Trajectory);  // reported, flight continues
  h.ground_alive = true;
  ASSERT_TRUE(h.run_until([&] { return h.status().failsafe == Failsafe::None; }, 3.0));
  EXPECT_EQ(h.status().rule, RuleKind::Trajectory);
}

TEST(ClosedLoopFailsafe, ReplansSwitchWithoutAJump) {
  SimHarness h;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  FigureEight fig;
  fig.centre_m = kHover;
  const trajectory::Trajectory whole = fig.trajectory(1, h.now() + 0.1);
  h.bridge->on_trajectory(whole, h.now());
  // Like the planner: every 0.3 s a new trajectory starting 0.1 s ahead, from the old one's state
  // there (its control points shifted by whole knot spans, i.e. the same curve re-issued).
  const std::size_t first = h.setpoints.size();
  for (int k = 1; k <= 30; ++k) {
    h.run_for(0.3);
    trajectory::Trajectory next = whole;
    next.trajectory_id = 1 + k;
    const int shift = static_cast<int>(std::floor((h.now() + 0.1 - whole.start_time_s) / whole.knot_span_s));
    next.control_points.erase(next.control_points.begin(), next.control_points.begin() + shift);
    next.start_time_s = whole.start_time_s + shift * whole.knot_span_s;
    h.bridge->on_trajectory(next, h.now());
  }
  h.run_for(0.3);
  double max_step = 0.0;
  for (std::size_t i = first + 1; i < h.setpoints.size(); ++i) {
    const double dt = h.setpoints[i].stamp_s - h.setpoints[i - 1].stamp_s;
    const double step = (h.setpoints[i].position - h.setpoints[i - 1].position).norm();
    if (dt > 1e-4) max_step = std::max(max_step, step / dt);
  }
  EXPECT_LE(max_step, 1.6);  // never faster than the trajectory itself (1.5 m/s peak): no jump
  EXPECT_EQ(h.status().trajectory_id, 31u);
  EXPECT_FALSE(logged(h, "refused"));
}

// ---------------------------------------------------------------------------------------------
// Bad input

TEST(ClosedLoopBadInput, BadTrajectoriesAreRefusedAndTheVehicleHolds) {
  SimHarness h;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  h.run_for(1.0);
  const Eigen::Vector3d held = h.true_position();
  FigureEight fig;
  fig.centre_m = kHover;

  trajectory::Trajectory nan = fig.trajectory(10, h.now());
  nan.control_points[5].x() = std::numeric_limits<double>::quiet_NaN();
  h.bridge->on_trajectory(nan, h.now());
  EXPECT_NE(h.status().last_event.find("trajectory 10 refused (non-finite)"), std::string::npos) << h.status().last_event;

  h.bridge->on_trajectory(fig.trajectory(11, h.now() - 100.0), h.now());
  EXPECT_NE(h.status().last_event.find("trajectory 11 refused (too-old)"), std::string::npos) << h.status().last_event;
  h.bridge->on_trajectory(fig.trajectory(12, h.now() + 100.0), h.now());
  EXPECT_NE(h.status().last_event.find("trajectory 12 refused (too-early)"), std::string::npos) << h.status().last_event;
  trajectory::Trajectory empty;
  empty.trajectory_id = 13;
  empty.start_time_s = h.now();
  h.bridge->on_trajectory(empty, h.now());
  EXPECT_NE(h.status().last_event.find("trajectory 13 refused (bad-shape)"), std::string::npos) << h.status().last_event;
  FigureEight far = fig;
  far.centre_m = kHover + Eigen::Vector3d(3, 0, 0);  // starts 3 m away from the vehicle
  h.bridge->on_trajectory(far.trajectory(14, h.now()), h.now());
  h.run_for(0.1);
  EXPECT_NE(h.status().last_event.find("trajectory 14 refused (jump)"), std::string::npos) << h.status().last_event;

  h.run_for(3.0);
  EXPECT_EQ(h.status().rule, RuleKind::Hold);
  EXPECT_LT((h.true_position() - held).norm(), 0.05);
  for (const auto& s : h.setpoints) EXPECT_TRUE(s.position.allFinite());
}

TEST(ClosedLoopBadInput, CommandsWithoutLinkOrWhileDisarmed) {
  SimHarness h;
  h.link_up = false;
  h.run_for(1.0);
  for (CommandKind k : {CommandKind::Arm, CommandKind::Takeoff, CommandKind::Land, CommandKind::StartFollowing}) {
    const auto r = h.command(k, 1.5F);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->result, CommandResult::NoLink) << command_name(static_cast<std::uint8_t>(k));
  }
  h.link_up = true;
  ASSERT_TRUE(h.run_until([&] { return h.status().link_up && h.odometry; }, 3.0));
  for (CommandKind k : {CommandKind::Takeoff, CommandKind::Land, CommandKind::Hold, CommandKind::StartFollowing}) {
    const auto r = h.command(k, 1.5F);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->result, CommandResult::Refused) << command_name(static_cast<std::uint8_t>(k));
    EXPECT_EQ(r->message, "disarmed: arm first");
  }
  EXPECT_EQ(h.command(CommandKind::Disarm)->message, "already disarmed");
  const auto unknown = h.bridge->status(h.now());  // an unknown code
  h.bridge->on_command(CommandRequest{99, 42, 0.0F}, h.now());
  EXPECT_EQ(h.replies.back().result, CommandResult::Refused);
  EXPECT_EQ(h.replies.back().message, "unknown command code 42");
  EXPECT_TRUE(h.setpoints.empty());  // nothing was ever commanded
  (void)unknown;
}

TEST(ClosedLoopBadInput, TakeoffChecks) {
  SimHarness h;
  ASSERT_TRUE(h.run_until([&] { return h.status().link_up && h.odometry; }, 3.0));
  ASSERT_EQ(h.command(CommandKind::Arm)->result, CommandResult::Accepted);
  EXPECT_NE(h.command(CommandKind::Takeoff, 0.2F)->message.find("outside"), std::string::npos);
  EXPECT_NE(h.command(CommandKind::Takeoff, std::numeric_limits<float>::quiet_NaN())->message.find("outside"),
            std::string::npos);
  EXPECT_NE(h.command(CommandKind::Takeoff, 50.0F)->message.find("outside"), std::string::npos);
  // A second command while the take-off sequence runs is rejected for now.
  h.bridge->on_command(CommandRequest{77, static_cast<std::uint8_t>(CommandKind::Takeoff), 1.5F}, h.now());
  const auto busy = h.command(CommandKind::StartFollowing);
  EXPECT_EQ(busy->result, CommandResult::TemporarilyRejected);
  EXPECT_EQ(busy->message, "busy with takeoff");
  EXPECT_EQ(h.command(CommandKind::Disarm)->result, CommandResult::TemporarilyRejected);
  ASSERT_TRUE(h.run_until([&] { return h.status().phase == FlightPhase::Airborne; }, 10.0));
  const auto disarm = h.command(CommandKind::Disarm);
  EXPECT_EQ(disarm->result, CommandResult::Refused);
  EXPECT_EQ(disarm->message, "in the air: land first");
  EXPECT_EQ(h.command(CommandKind::Arm)->message, "already armed");
  EXPECT_EQ(h.command(CommandKind::Takeoff, 2.0F)->message, "not on the ground (airborne)");
}

TEST(ClosedLoopBadInput, CorruptedAndTruncatedStreamIsSurvived) {
  SimHarness h;
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  h.mangle_to_bridge = [&](std::vector<std::uint8_t>& d) {
    const double r = u(rng);
    if (r < 0.05) d[std::uniform_int_distribution<std::size_t>(0, d.size() - 1)(rng)] ^= 0x5A;  // bit errors
    else if (r < 0.08) d.resize(d.size() / 2);                                               // truncated
    else if (r < 0.10) d.insert(d.begin(), {0xFD, 0x09, 0x00, 0x00});                         // garbage in front
  };
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  FigureEight fig;
  fig.centre_m = kHover;
  fig.laps = 1.0;
  const trajectory::Trajectory t = fig.trajectory(1, h.now() + 0.1);
  const trajectory::UniformBspline ref = t.position_spline();
  h.bridge->on_trajectory(t, h.now());
  double sum_sq = 0.0;
  int n = 0;
  h.after_tick = [&] {
    if (h.now() < ref.start_time() || h.now() > ref.end_time()) return;
    sum_sq += (h.true_position() - ref.position(h.now())).squaredNorm();
    ++n;
  };
  h.run_for(ref.duration() + 0.5);
  const auto c = h.bridge->parser_counters();
  std::printf("[ corrupted stream ] bad_crc %lu, incomplete %lu, bytes dropped %lu; RMS %.3f m\n",
              static_cast<unsigned long>(c.bad_crc), static_cast<unsigned long>(c.incomplete),
              static_cast<unsigned long>(c.bytes_dropped), std::sqrt(sum_sq / n));
  EXPECT_GT(c.bad_crc, 10u);
  EXPECT_GT(c.incomplete, 10u);
  EXPECT_LE(std::sqrt(sum_sq / n), 0.10);  // a lost odometry sample now and then changes nothing
  EXPECT_EQ(h.status().failsafe, Failsafe::TrajectoryFinished);
  EXPECT_EQ(h.status().link_drops, 0u);
}

TEST(ClosedLoopBadInput, FlightControllerThatNeverAnswers) {
  SimHarness h;
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  h.run_for(1.0);
  h.fc_answers_commands = false;
  const auto land = h.command(CommandKind::Land);
  ASSERT_TRUE(land);
  EXPECT_EQ(land->result, CommandResult::Timeout);
  EXPECT_EQ(land->message, "land: flight controller never answered (3 attempts)");
  // Left holding, still in OFFBOARD with the setpoint stream running.
  h.run_for(2.0);
  EXPECT_EQ(h.status().phase, FlightPhase::Airborne);
  EXPECT_TRUE(h.status().offboard);
  EXPECT_LT((h.true_position() - kHover).norm(), 0.1);
  EXPECT_EQ(h.setpoints.back().source, SetpointSource::Hold);
  h.fc_answers_commands = true;
  EXPECT_EQ(h.command(CommandKind::Land)->result, CommandResult::Accepted);
}

TEST(ClosedLoopBadInput, ArmThatIsNeverAnsweredTimesOut) {
  SimHarness h;
  ASSERT_TRUE(h.run_until([&] { return h.status().link_up && h.odometry; }, 3.0));
  h.fc_answers_commands = false;
  const auto arm = h.command(CommandKind::Arm);
  ASSERT_TRUE(arm);
  EXPECT_EQ(arm->result, CommandResult::Timeout);
  EXPECT_FALSE(h.autopilot.armed());
  EXPECT_EQ(h.status().phase, FlightPhase::Ground);
}

TEST(ClosedLoop, HundredHertz) {
  SimHarness h(sim_bridge_config(), 100.0);
  ASSERT_TRUE(h.arm_takeoff_follow(1.5));
  FigureEight fig;
  fig.centre_m = kHover;
  fig.laps = 1.0;
  const trajectory::Trajectory t = fig.trajectory(1, h.now() + 0.1);
  h.bridge->on_trajectory(t, h.now());
  const std::size_t before = h.setpoints.size();
  h.run_for(5.0);
  EXPECT_NEAR(static_cast<double>(h.setpoints.size() - before), 500.0, 2.0);
}

}  // namespace
}  // namespace kestrel::fc::test
