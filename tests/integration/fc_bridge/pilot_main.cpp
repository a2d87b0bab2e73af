// kestrel-test-fc-pilot: drives kestrel-fc-bridge through its topics for the process-level
// scenarios, with no planner: commands on vehicle/command (answers on vehicle/command_ack),
// B-spline figure-eights on planner/trajectory, and judges from kestrel-sim's sim/truth (the true
// vehicle; vehicle/odometry when no simulator publishes truth) and vehicle/status. Run it as --name planner where it is the trajectory source (its health is what
// the bridge watches). Exit 0 when the scenario met its target, 1 otherwise.
//
//   --scenario figure8      arm, take off to 1.5 m, follow a figure-eight (1.5 m/s peak), land;
//                           RMS tracking error (odometry vs trajectory at the odometry stamps)
//                           must be <= --rms-limit-m
//   --scenario kill-source  the same start, then dies abruptly (_Exit) after --kill-after-s
//   --scenario kill-check   (another process) waits for the source's death to show as the
//                           planner-lost failsafe, then checks the vehicle stops and holds within
//                           --hold-limit-m of where it stopped for --hold-s (every sample of them,
//                           none more than 1 s apart), then lands
//   --scenario linkdrop     figure-eight; 5 s into it creates --drop-trigger (kestrel-test-udp-relay
//                           cuts the link for 2 s); expects the loss and the recovery on vehicle/status,
//                           then flies a new figure-eight from where it holds and lands
// Times in the scenarios are the flight's own (the stamps of the odometry and truth received):
// a flight is judged once samples stamped past its end have arrived, never after a sleep.
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "check_thread.hpp"
#include "figure_eight.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/trajectory/trajectory_msg.hpp"
#include "kestrel_msgs/msg/BsplineTrajectory.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "kestrel_msgs/msg/VehicleCommand.h"
#include "kestrel_msgs/msg/VehicleCommandAck.h"
#include "kestrel_msgs/msg/VehicleStatus.h"
#include "nav_msgs/msg/Odometry.h"
#include "wait_until.hpp"
#include "test_program.hpp"

using namespace kestrel::runtime;
namespace VC = kestrel_msgs::msg::VehicleCommand_Constants;
namespace VS = kestrel_msgs::msg::VehicleStatus_Constants;

namespace {

struct Options {
  std::string scenario = "figure8", drop_trigger;
  double rms_limit_m = 0.10, hold_limit_m = 0.5, hold_s = 10.0, kill_after_s = 6.0, timeout_s = 120.0;
};

struct OdomSample {
  double stamp_s;
  Eigen::Vector3d position;
  double speed;
};

class Pilot {
 public:
  Pilot(Node& node, Options o)
      : node_(node), o_(std::move(o)), command_pub_(node, kestrel::topics::vehicle_command),
        trajectory_pub_(node, kestrel::topics::planner_trajectory), status_(node, kestrel::topics::vehicle_status),
        odom_sub_(node, kestrel::topics::odometry,
                  Subscriber<nav_msgs::msg::Odometry>::Callback(
                      [this](const nav_msgs::msg::Odometry& m, const SampleMeta&) {
                        const auto& v = m.twist().twist().linear();
                        std::lock_guard<std::mutex> l(mutex_);
                        odom_.push_back({to_seconds(m.header().stamp()), from_msg(m.pose().pose().position()),
                                         std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z())});
                      }),
                  SubscriberOptions{Delivery::Immediate, 0}),
        truth_sub_(node, kestrel::topics::sim_truth,
                   Subscriber<kestrel_msgs::msg::SimTruth>::Callback(
                       [this](const kestrel_msgs::msg::SimTruth& m, const SampleMeta& meta) {
                         const auto& v = m.vehicle_velocity();
                         std::lock_guard<std::mutex> l(mutex_);
                         // How far the truth's stamp lags its publication (30 Hz: normally < 40 ms).
                         truth_lag_s_ = std::max(truth_lag_s_, 1e-9 * static_cast<double>(meta.source_stamp_ns) -
                                                                   to_seconds(m.header().stamp()));
                         truth_.push_back({to_seconds(m.header().stamp()), from_msg(m.vehicle_pose().position()),
                                           std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z())});
                       }),
                   SubscriberOptions{Delivery::Immediate, 0}),
        ack_sub_(node, kestrel::topics::vehicle_command_ack,
                 Subscriber<kestrel_msgs::msg::VehicleCommandAck>::Callback(
                     [this](const kestrel_msgs::msg::VehicleCommandAck& m, const SampleMeta&) {
                       std::lock_guard<std::mutex> l(mutex_);
                       acks_.push_back(m);
                     }),
                 SubscriberOptions{Delivery::Immediate, 0}) {
    thread_ = kestrel::test::check_thread(node_, "scenario " + o_.scenario, [this] { return run(); });
  }
  ~Pilot() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  bool wait(const std::function<bool()>& pred, double timeout_s, const std::string& what) {
    return kestrel::test::wait_until(node_, pred, timeout_s, what);
  }
  // The odometry, and the truth if there is any, has samples stamped at or after t: the flight
  // up to t is recorded (both are judged).
  bool recorded_until(double t) {
    std::lock_guard<std::mutex> l(mutex_);
    return !odom_.empty() && odom_.back().stamp_s >= t && (truth_.empty() || truth_.back().stamp_s >= t);
  }
  bool flown_until(double t, const std::string& what) {
    return wait([&] { return recorded_until(t); }, std::max(0.0, t - now_s()) + 30.0, what);
  }
  std::shared_ptr<const kestrel_msgs::msg::VehicleStatus> status() const { return status_.get(); }
  std::optional<OdomSample> odom() {
    std::lock_guard<std::mutex> l(mutex_);
    if (odom_.empty()) return std::nullopt;
    return odom_.back();
  }
  // The judge: the simulator's truth when it publishes one, else the bridge's odometry.
  std::optional<OdomSample> truth() {
    {
      std::lock_guard<std::mutex> l(mutex_);
      if (!truth_.empty()) return truth_.back();
    }
    return odom();
  }
  bool command(std::uint8_t code, float altitude = 0.0F) {
    const std::uint32_t id = next_id_++;
    kestrel_msgs::msg::VehicleCommand c;
    c.header().stamp(to_time_msg(now_ns()));
    c.request_id(id);
    c.command(code);
    c.altitude_m(altitude);
    // A command published before the bridge's reader has matched this writer is lost (volatile
    // QoS); on a loaded machine that matching can lag the bridge's own topics reaching us.
    if (!wait([&] { return command_pub_.matched_subscribers() > 0; }, 10.0, "the bridge's command reader")) return false;
    command_pub_.publish(c);
    std::optional<kestrel_msgs::msg::VehicleCommandAck> ack;
    wait([&] {
      std::lock_guard<std::mutex> l(mutex_);
      for (const auto& a : acks_)
        if (a.request_id() == id) ack = a;
      return ack.has_value();
    }, 15.0, "a command ack");
    if (!ack) return false;
    spdlog::info("command {} -> result {}: {}", code, ack->result(), ack->message());
    return ack->result() == 0;
  }
  void publish(const kestrel::trajectory::Trajectory& t) {
    kestrel_msgs::msg::BsplineTrajectory m;
    m.header().stamp(to_time_msg(now_ns()));
    m.header().frame_id("world");
    kestrel::trajectory::to_msg(t, &m);
    trajectory_pub_.publish(m);
  }
  // Tracking error against a trajectory over its duration: of the true vehicle (sim/truth) when
  // there is truth, also of the odometry (which checks the bridge's clock map and frames too).
  std::pair<double, double> rms_and_max(const kestrel::trajectory::Trajectory& t) {
    const auto spline = t.position_spline();
    auto error = [&](const std::vector<OdomSample>& samples, const char* what) -> std::pair<double, double> {
      double sum = 0, max = 0;
      int n = 0;
      for (const auto& s : samples) {
        if (s.stamp_s < spline.start_time() || s.stamp_s > spline.end_time()) continue;
        const double e = (s.position - spline.position(s.stamp_s)).norm();
        sum += e * e, max = std::max(max, e), ++n;
      }
      if (n == 0) return {1e9, 1e9};
      spdlog::info("{}: RMS tracking error {:.3f} m, max {:.3f} m ({} samples over {:.1f} s)", what,
                   std::sqrt(sum / n), max, n, spline.duration());
      return {std::sqrt(sum / n), max};
    };
    std::lock_guard<std::mutex> l(mutex_);
    const auto from_odometry = error(odom_, "vehicle/odometry");
    if (truth_.empty()) return from_odometry;
    const auto from_truth = error(truth_, "sim/truth");
    if (truth_lag_s_ > 0.1) {
      // kestrel-sim stamps truth with its sim time, which falls behind the wall clock after a
      // physics overrun on a loaded machine: such stamps cannot be compared with trajectory times.
      spdlog::warn("sim/truth stamps lag their publication by up to {:.3f} s: judging from vehicle/odometry", truth_lag_s_);
      return from_odometry;
    }
    return from_truth;
  }

  bool take_off_and_follow() {
    if (!wait([&] { return status() && status()->link_up() && odom(); }, 30.0, "the flight-controller link")) return false;
    if (!command(VC::ARM) || !command(VC::TAKEOFF, 1.5F)) return false;
    if (!wait([&] { auto o = odom(); return o && o->position.z() > 1.35 && o->speed < 0.2; }, 20.0, "1.5 m")) return false;
    // START_FOLLOWING is accepted only in the bridge's airborne phase, which vehicle/status reports.
    if (!wait([&] { return status()->flight_phase() == VS::PHASE_AIRBORNE; }, 10.0, "the bridge's airborne phase"))
      return false;
    return command(VC::START_FOLLOWING);
  }
  kestrel::trajectory::Trajectory figure_eight(std::uint32_t id, double laps) {
    kestrel::fc::test::FigureEight fig;
    const Eigen::Vector3d here = odom()->position;
    fig.centre_m = Eigen::Vector3d(here.x(), here.y(), 1.5);
    fig.laps = laps;
    return fig.trajectory(id, now_s() + 0.2);
  }
  bool land() {
    if (!command(VC::LAND)) return false;
    return wait([&] { return status() && !status()->armed(); }, 40.0, "landed and disarmed");
  }

  struct HoldWindow {
    std::size_t samples = 0;
    double largest_gap_s = 0.0, worst_m = 0.0;
  };
  // The judge's samples (truth, else odometry) over [from.stamp_s, from.stamp_s + seconds]: how
  // far from `from` they strayed, and the largest gap between them (the window was watched).
  HoldWindow hold_window(const OdomSample& from, double seconds) {
    std::lock_guard<std::mutex> l(mutex_);
    const std::vector<OdomSample>& samples = truth_.empty() ? odom_ : truth_;
    HoldWindow h;
    double last = from.stamp_s;
    for (const auto& s : samples) {
      if (s.stamp_s < from.stamp_s || s.stamp_s > from.stamp_s + seconds) continue;
      ++h.samples;
      h.largest_gap_s = std::max(h.largest_gap_s, s.stamp_s - last);
      h.worst_m = std::max(h.worst_m, (s.position - from.position).norm());
      last = s.stamp_s;
    }
    h.largest_gap_s = std::max(h.largest_gap_s, from.stamp_s + seconds - last);
    return h;
  }

  bool run() {
    if (o_.scenario == "figure8") {
      if (!take_off_and_follow()) return false;
      const auto t = figure_eight(1, 2.0);
      publish(t);
      if (!flown_until(t.end_time_s(), "odometry and truth stamped past the figure-eight's end")) return false;
      const auto [rms, max] = rms_and_max(t);
      spdlog::info("RMS tracking error {:.3f} m (max {:.3f} m), limit {:.3f} m", rms, max, o_.rms_limit_m);
      return land() && rms <= o_.rms_limit_m;
    }
    if (o_.scenario == "kill-source") {
      if (!take_off_and_follow()) return false;
      const auto t = figure_eight(1, 4.0);
      publish(t);
      if (!flown_until(t.start_time_s + o_.kill_after_s, "the figure-eight flown for --kill-after-s")) return false;
      spdlog::warn("trajectory source dying now");
      std::_Exit(9);  // no clean shutdown: its health just stops
    }
    if (o_.scenario == "kill-check") {
      if (!wait([&] { return status() && status()->following(); }, 60.0, "following")) return false;
      if (!wait([&] { return status()->failsafe() == VS::FAILSAFE_PLANNER_LOST; }, 60.0, "the planner-lost failsafe"))
        return false;
      spdlog::info("failsafe: {}", status()->failsafe_reason());
      if (!wait([&] { return truth()->speed < 0.05; }, 10.0, "the vehicle to stop")) return false;
      const OdomSample stopped = *truth();
      // The hold is judged on the samples of the --hold-s that follow, which must all be there.
      if (!flown_until(stopped.stamp_s + o_.hold_s, "samples covering the hold")) return false;
      const HoldWindow h = hold_window(stopped, o_.hold_s);
      spdlog::info("stopped at ({:.2f}, {:.2f}, {:.2f}); held within {:.3f} m for {:.0f} s (limit {:.2f} m; {} samples, "
                   "largest gap {:.3f} s)", stopped.position.x(), stopped.position.y(), stopped.position.z(), h.worst_m,
                   o_.hold_s, o_.hold_limit_m, h.samples, h.largest_gap_s);
      return land() && h.samples > 0 && h.largest_gap_s <= 1.0 && h.worst_m <= o_.hold_limit_m;
    }
    if (o_.scenario == "linkdrop") {
      if (!take_off_and_follow()) return false;
      const auto first = figure_eight(1, 4.0);
      publish(first);
      if (!flown_until(first.start_time_s + 5.0, "5 s of the figure-eight")) return false;
      std::ofstream(o_.drop_trigger) << "drop\n";
      if (!wait([&] { return !status()->link_up(); }, 5.0, "the link loss on vehicle/status")) return false;
      spdlog::info("link loss reported: failsafe {} ({})", status()->failsafe(), status()->failsafe_reason());
      if (!wait([&] { return status()->link_up() && status()->offboard(); }, 10.0, "the link and OFFBOARD back"))
        return false;
      spdlog::info("link back after {} drop(s)", status()->link_drops());
      // The bridge holds where the failsafe left it: the flight goes on from there once it is still.
      if (!wait([&] { return odom() && odom()->speed < 0.1; }, 10.0, "the vehicle holding after the drop")) return false;
      const auto t = figure_eight(2, 1.0);
      publish(t);
      if (!flown_until(t.end_time_s(), "odometry and truth stamped past the second figure-eight's end")) return false;
      const auto [rms, max] = rms_and_max(t);
      spdlog::info("after the drop: RMS tracking error {:.3f} m (max {:.3f} m)", rms, max);
      return land() && rms <= o_.rms_limit_m && status()->link_drops() == 1;
    }
    spdlog::error("unknown scenario '{}'", o_.scenario);
    return false;
  }

  Node& node_;
  Options o_;
  Publisher<kestrel_msgs::msg::VehicleCommand> command_pub_;
  Publisher<kestrel_msgs::msg::BsplineTrajectory> trajectory_pub_;
  Latest<kestrel_msgs::msg::VehicleStatus> status_;
  std::mutex mutex_;
  std::vector<OdomSample> odom_, truth_;
  double truth_lag_s_ = 0.0;
  std::vector<kestrel_msgs::msg::VehicleCommandAck> acks_;
  Subscriber<nav_msgs::msg::Odometry> odom_sub_;
  Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  Subscriber<kestrel_msgs::msg::VehicleCommandAck> ack_sub_;
  std::atomic<std::uint32_t> next_id_{static_cast<std::uint32_t>(::getpid()) * 1000U};  // unique across pilots
  std::thread thread_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string scenario = "figure8", rms = "0.10", hold = "0.5", hold_s = "10", kill = "6", trigger;
  return kestrel::test::run_program(
      argc, argv, "test-fc-pilot",
      "Flies kestrel-fc-bridge through its topics (issue scenarios, no planner)",
      {{"--scenario", "figure8 | kill-source | kill-check | linkdrop", &scenario},
       {"--rms-limit-m", "figure-eight RMS tracking error target", &rms},
       {"--hold-limit-m", "kill-check: hold radius target", &hold},
       {"--hold-s", "kill-check: how long to watch the hold", &hold_s},
       {"--kill-after-s", "kill-source: seconds of following before dying", &kill},
       {"--drop-trigger", "linkdrop: file that makes kestrel-test-udp-relay cut the link", &trigger}},
      [&](Node& node) {
        Options o;
        o.scenario = scenario;
        o.rms_limit_m = std::stod(rms);
        o.hold_limit_m = std::stod(hold);
        o.hold_s = std::stod(hold_s);
        o.kill_after_s = std::stod(kill);
        o.drop_trigger = trigger;
        return std::make_shared<Pilot>(node, o);
      });
}
