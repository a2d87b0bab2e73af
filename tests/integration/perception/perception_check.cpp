// kestrel-test-perception-check: judges a running kestrel-perception from real topics against
// kestrel-sim's sim/truth (perception issue: the process's integration test).
//
// It arms the vehicle and takes it off to --takeoff-m through kestrel-fc-bridge
// (vehicle/command), waits until it hovers, then watches a window of --duration seconds of depth
// stamps (it ends when a depth frame stamped past it arrives; then it waits for perception's
// outputs stamped past it and a health report made after those, so the window is complete):
//   camera/depth/image_rect_raw   stamps (the reference for rate and stamp checks)
//   perception/obstacles          stamps, reception times, the obstacles
//   perception/scan               decoded with kestrel-map's own conversion; geometry
//   sim/truth                     vehicle pose and agents (interpolated to each depth stamp)
//   system/health                 perception's counters and timings
// and checks, printing one ok/FAIL line each (exit 0 only if all pass):
//   - obstacles arrive for >= 95 % of the depth frames of the window, every obstacles and scan
//     header.stamp is the stamp of a depth image, exactly (ns), and stamps increase;
//   - every agent that has been wholly in view (its box above the ground cut inside the image,
//     front within 4.7 m) for >= 1 s is reported as a final, confirmed dynamic obstacle within
//     0.6 m of its true centre in >= --min-recall of those frames, with mean position error
//     <= --max-mean-error-m and 95th percentile <= --max-p95-error-m; the mean velocity error
//     >= 0.6 s after the agent's last turn <= --max-velocity-error-mps (identity switches are
//     printed, not judged);
//   - confirmed dynamic obstacles farther than 1 m from every agent (the box, the post, ghosts)
//     in <= 1 % of the frames;
//   - every scan decodes with kestrel-map's from_msg, all its points are within max_range_m of
//     its sensor_origin (kestrel-map marks them: hits), and sensor_origin is within 5 cm of the
//     true camera centre;
//   - perception's health: no frame dropped as garbage, wrong size or bad encoding, and under
//     5 % of the window's images dropped for any reason.
// Latencies (depth stamp -> obstacles received) and perception's "total" timing are printed,
// not judged (the machine is shared).
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include "kestrel/common/camera.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/evaluation/mot_eval.hpp"
#include "kestrel/evaluation/truth_msg.hpp"
#include "kestrel/evaluation/truth_track.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/Scan.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "kestrel_msgs/msg/VehicleCommand.h"
#include "kestrel_msgs/msg/VehicleCommandAck.h"
#include "kestrel_msgs/msg/VehicleStatus.h"
#include "map_messages.hpp"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"
#include "wait_until.hpp"
#include "test_program.hpp"

using namespace kestrel::runtime;
namespace VC = kestrel_msgs::msg::VehicleCommand_Constants;
namespace OC = kestrel_msgs::msg::Obstacle_Constants;

namespace {

struct Options {
  double takeoff_m = 1.2, duration_s = 12.0, timeout_s = 60.0;
  double min_recall = 0.95, max_mean_error_m = 0.10, max_p95_error_m = 0.3, max_velocity_error_mps = 0.3;
  Eigen::Vector3d camera_translation_m{0.1, 0.0, 0.0};
};

using kestrel::evaluation::AgentTruth;
using kestrel::evaluation::TruthSample;
struct SeenObstacle {
  std::uint32_t id;
  bool confirmed_dynamic;  // dynamic, final, not lost: what the planner and the map act on
  Eigen::Vector3d position, velocity;
};
struct ObstacleFrame {
  std::int64_t stamp_ns, received_ns;
  std::vector<SeenObstacle> obstacles;
};
struct ScanRecord {
  std::int64_t stamp_ns;
  std::string decode_error;
  Eigen::Vector3d origin;
  std::size_t points = 0, beyond_range = 0;
};

double seconds(std::int64_t ns) { return 1e-9 * static_cast<double>(ns); }

class Checker {
 public:
  Checker(Node& node, Options o)
      : node_(node),
        o_(std::move(o)),
        camera_(kestrel::PinholeCamera::d455_848x480()),
        T_body_camera_(kestrel::camera_extrinsic(o_.camera_translation_m, 0.0, 0.0, 0.0)),
        command_pub_(node, kestrel::topics::vehicle_command),
        status_(node, kestrel::topics::vehicle_status),
        ack_sub_(node, kestrel::topics::vehicle_command_ack,
                 Subscriber<kestrel_msgs::msg::VehicleCommandAck>::Callback(
                     [this](const kestrel_msgs::msg::VehicleCommandAck& m, const SampleMeta&) {
                       std::lock_guard<std::mutex> l(mutex_);
                       acks_.push_back(m);
                     }),
                 SubscriberOptions{Delivery::Immediate, 0}),
        depth_sub_(node, kestrel::topics::depth_image,
                   Subscriber<sensor_msgs::msg::Image>::Callback(
                       [this](const sensor_msgs::msg::Image& m, const SampleMeta&) {
                         std::lock_guard<std::mutex> l(mutex_);
                         depth_stamps_.push_back(to_ns(m.header().stamp()));
                       }),
                   SubscriberOptions{Delivery::Immediate, 0}),
        info_sub_(node, kestrel::topics::depth_camera_info,
                  Subscriber<sensor_msgs::msg::CameraInfo>::Callback(
                      [this](const sensor_msgs::msg::CameraInfo& m, const SampleMeta&) {
                        std::lock_guard<std::mutex> l(mutex_);
                        depth_stamps_.push_back(to_ns(m.header().stamp()));  // kestrel-sim stamps it as its image
                      }),
                  SubscriberOptions{Delivery::Immediate, 0}),
        obstacles_sub_(node, kestrel::topics::perception_obstacles,
                       Subscriber<kestrel_msgs::msg::ObstacleArray>::Callback(
                           [this](const kestrel_msgs::msg::ObstacleArray& m, const SampleMeta& meta) {
                             on_obstacles(m, meta);
                           }),
                       SubscriberOptions{Delivery::Immediate, 0}),
        scan_sub_(node, kestrel::topics::perception_scan,
                  Subscriber<kestrel_msgs::msg::Scan>::Callback(
                      [this](const kestrel_msgs::msg::Scan& m, const SampleMeta&) { on_scan(m); }),
                  SubscriberOptions{Delivery::Immediate, 0}),
        truth_sub_(node, kestrel::topics::sim_truth,
                   Subscriber<kestrel_msgs::msg::SimTruth>::Callback(
                       [this](const kestrel_msgs::msg::SimTruth& m, const SampleMeta&) { on_truth(m); }),
                   SubscriberOptions{Delivery::Immediate, 0}),
        health_sub_(node, kestrel::topics::health,
                    Subscriber<kestrel_msgs::msg::Health>::Callback(
                        [this](const kestrel_msgs::msg::Health& h, const SampleMeta&) { on_health(h); }),
                    SubscriberOptions{Delivery::Immediate, 0}) {
    thread_ = std::thread([this] {
      int code = 1;
      try {
        code = run();
      } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
      }
      std::fflush(stdout);
      node_.request_stop(code);
    });
  }
  ~Checker() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  // ---- collection (Fast DDS threads) ----

  void on_obstacles(const kestrel_msgs::msg::ObstacleArray& m, const SampleMeta& meta) {
    ObstacleFrame f{to_ns(m.header().stamp()), meta.reception_stamp_ns, {}};
    for (const auto& o : m.obstacles()) {
      f.obstacles.push_back({o.id(), o.classification() == OC::CLASS_DYNAMIC && o.class_final() && !o.lost(),
                             from_msg(o.position()), from_msg(o.velocity())});
    }
    std::lock_guard<std::mutex> l(mutex_);
    if (m.header().frame_id() != "world") ++wrong_frame_id_;
    obstacles_.push_back(std::move(f));
  }

  void on_scan(const kestrel_msgs::msg::Scan& m) {
    ScanRecord r;
    r.stamp_ns = to_ns(m.header().stamp());
    kestrel::mapping::Scan scan;  // what kestrel-map makes of it
    r.decode_error = kestrel::mapping::msgs::from_msg(m, &scan);
    if (r.decode_error.empty()) {
      r.origin = scan.sensor_origin_m;
      r.points = scan.points_m.size();
      for (const Eigen::Vector3f& p : scan.points_m) {
        r.beyond_range += !((p.cast<double>() - scan.sensor_origin_m).norm() <= scan.max_range_m);
      }
    }
    std::lock_guard<std::mutex> l(mutex_);
    if (m.header().frame_id() != "world") ++wrong_frame_id_;
    scans_.push_back(std::move(r));
  }

  void on_truth(const kestrel_msgs::msg::SimTruth& m) {
    TruthSample s = kestrel::evaluation::from_msg(m);
    std::lock_guard<std::mutex> l(mutex_);
    truth_.add(std::move(s));
  }

  void on_health(const kestrel_msgs::msg::Health& h) {
    if (h.component_name() != "perception") return;
    std::lock_guard<std::mutex> l(mutex_);
    health_ = h;
    health_received_ns_ = now_ns();
    if (watching_) {
      for (const auto& t : h.timings()) {
        if (t.name() == "total" && t.samples() > 0) {
          total_p50_.push_back(t.p50_ms());
          total_p99_.push_back(t.p99_ms());
        }
        if (t.name() == "total_cpu" && t.samples() > 0) cpu_p50_.push_back(t.p50_ms());
      }
    }
  }

  // ---- the flight ----

  bool wait(const std::function<bool()>& pred, double timeout_s, const char* what) {
    if (kestrel::test::wait_until(node_, pred, timeout_s, what)) return true;
    std::printf("FAIL timed out after %.0f s waiting for %s\n", timeout_s, what);
    return false;
  }
  // Seen since the window started: a depth frame, an obstacle list and a scan stamped at or after t.
  bool stamped_from(std::int64_t t, bool outputs) {
    std::lock_guard<std::mutex> l(mutex_);
    const auto at_or_after = [t](std::int64_t s) { return s >= t; };
    if (!outputs) return std::any_of(depth_stamps_.begin(), depth_stamps_.end(), at_or_after);
    return std::any_of(obstacles_.begin(), obstacles_.end(), [&](const ObstacleFrame& f) { return f.stamp_ns >= t; }) &&
           std::any_of(scans_.begin(), scans_.end(), [&](const ScanRecord& r) { return r.stamp_ns >= t; });
  }

  bool command(std::uint8_t code, float altitude = 0.0F) {
    const std::uint32_t id = next_id_++;
    kestrel_msgs::msg::VehicleCommand c;
    c.header().stamp(to_time_msg(now_ns()));
    c.request_id(id);
    c.command(code);
    c.altitude_m(altitude);
    command_pub_.publish(c);
    std::optional<kestrel_msgs::msg::VehicleCommandAck> ack;
    wait(
        [&] {
          std::lock_guard<std::mutex> l(mutex_);
          for (const auto& a : acks_)
            if (a.request_id() == id) ack = a;
          return ack.has_value();
        },
        15.0, "a command ack");
    if (!ack) return false;
    spdlog::info("command {} -> result {}: {}", code, ack->result(), ack->message());
    return ack->result() == 0;
  }

  std::optional<TruthSample> latest_truth() {
    std::lock_guard<std::mutex> l(mutex_);
    if (truth_.empty()) return std::nullopt;
    return truth_.newest();
  }

  std::map<std::string, std::uint64_t> counters() {
    std::map<std::string, std::uint64_t> c;
    std::lock_guard<std::mutex> l(mutex_);
    if (health_)
      for (const auto& k : health_->counters()) c[k.name()] = k.value();
    return c;
  }

  int run() {
    if (!wait([&] { return status_.get() && status_.get()->link_up() && latest_truth(); }, 30.0,
              "the flight-controller link and sim/truth")) {
      return 1;
    }
    if (o_.takeoff_m > 0.0) {
      if (!command(VC::ARM) || !command(VC::TAKEOFF, static_cast<float>(o_.takeoff_m))) return 1;
      if (!wait([&] {
            auto t = latest_truth();
            return t && t->position_m.z() > o_.takeoff_m - 0.1 && t->velocity_mps.norm() < 0.2;
          }, 30.0, "the vehicle to hover")) {
        return 1;
      }
    }
    if (!wait([&] { return counters().count("frames_processed") > 0; }, 10.0, "perception's health")) return 1;
    const auto c0 = counters();
    const std::int64_t t0 = now_ns();
    {
      std::lock_guard<std::mutex> l(mutex_);
      watching_ = true;
    }
    spdlog::info("hovering; watching {:.0f} s of depth stamps", o_.duration_s);
    // The window [t0, t1) of depth stamps (the stack's clock) ends with the first frame past it;
    // perception's answers to the frames in it come after, and its counters in the next report.
    const std::int64_t t1 = t0 + static_cast<std::int64_t>(o_.duration_s * 1e9);
    if (!wait([&] { return stamped_from(t1, false); }, o_.duration_s + 30.0, "a depth frame stamped past the window"))
      return 1;
    if (!wait([&] { return stamped_from(t1, true); }, 10.0, "perception/obstacles and perception/scan stamped past the window"))
      return 1;
    const std::int64_t answered_ns = now_ns();
    if (!wait([&] {
          std::lock_guard<std::mutex> l(mutex_);
          return health_received_ns_ > answered_ns;
        }, 5.0, "perception's next health report"))
      return 1;
    const auto c1 = counters();
    std::lock_guard<std::mutex> l(mutex_);
    watching_ = false;
    return judge(t0, t1, c0, c1);
  }

  // ---- judging ----

  // Truth interpolated to a depth stamp (evaluation/truth_track.hpp: across gaps of at most 0.1 s).
  std::optional<TruthSample> truth_at(std::int64_t stamp_ns) const { return truth_.at(seconds(stamp_ns)); }

  Eigen::Isometry3d T_world_camera(const TruthSample& t) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = t.attitude.normalized().toRotationMatrix();
    T.translation() = t.position_m;
    return T * T_body_camera_;
  }

  // Wholly in view: every corner of the agent's box from 0.3 m up (the ground cut is 0.15 m)
  // inside the image, its front between 0.5 and 4.7 m deep (perception's range is 0.3..5 m).
  bool in_view(const AgentTruth& a, const Eigen::Isometry3d& T_world_camera) const {
    const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
    const Eigen::Vector3d& p = a.position_m;
    const Eigen::Vector3d& r = a.semi_axes_m;
    const double z_lo = std::max(0.3, p.z() - r.z()), z_hi = p.z() + r.z();
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner(p.x() + ((k & 1) ? r.x() : -r.x()), p.y() + ((k & 2) ? r.y() : -r.y()),
                                   (k & 4) ? z_hi : z_lo);
      double u = 0, v = 0;
      if (!camera_.project(T_camera_world * corner, &u, &v) || u < 0 || v < 0 || u > camera_.width - 1 ||
          v > camera_.height - 1) {
        return false;
      }
    }
    const double front = (T_camera_world * p).z() - r.x();
    return front >= 0.5 && front <= 4.7;
  }

  int judge(std::int64_t t0, std::int64_t t1, const std::map<std::string, std::uint64_t>& c0,
            std::map<std::string, std::uint64_t> c1) {
    int fail = 0;
    const auto line = [&](bool ok, const char* fmt, auto... args) {
      std::printf("%s ", ok ? "ok  " : "FAIL");
      std::printf(fmt, args...);
      std::printf("\n");
      fail |= !ok;
    };
    const double window_s = seconds(t1 - t0);
    // The depth stamps seen on the image and on camera_info (the same stamps; best effort may
    // lose a sample of either).
    const std::set<std::int64_t> depth(depth_stamps_.begin(), depth_stamps_.end());
    const auto in_window = [&](std::int64_t s) { return s >= t0 && s < t1; };
    // An output stamp is a depth stamp if we saw that stamp; provably not one if the depth stamps
    // we saw just before and after it are < 50 ms apart (at 30 Hz no frame was missed between
    // them); else we missed the frame and cannot tell.
    long unverifiable = 0;
    const auto not_a_depth_stamp = [&](std::int64_t s) {
      if (depth.count(s)) return false;
      const auto next = depth.upper_bound(s);
      if (next == depth.begin() || next == depth.end() || *next - *std::prev(next) > 50'000'000) {
        ++unverifiable;
        return false;
      }
      return true;
    };

    // Rate and stamps.
    const long n_depth = std::count_if(depth.begin(), depth.end(), in_window);
    long n_obstacles = 0, not_depth = 0, not_increasing = 0;
    std::vector<double> latency_ms;
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
      const ObstacleFrame& f = obstacles_[i];
      not_depth += not_a_depth_stamp(f.stamp_ns);
      not_increasing += i > 0 && f.stamp_ns <= obstacles_[i - 1].stamp_ns;
      if (in_window(f.stamp_ns)) {
        ++n_obstacles;
        latency_ms.push_back(1e-6 * static_cast<double>(f.received_ns - f.stamp_ns));
      }
    }
    line(n_depth > 0 && n_obstacles >= 0.95 * n_depth,
         "perception/obstacles for %ld of %ld depth frames in %.1f s (%.1f Hz vs depth %.1f Hz; want >= 95 %%)",
         n_obstacles, n_depth, window_s, n_obstacles / window_s, n_depth / window_s);
    line(!obstacles_.empty() && not_depth == 0 && unverifiable <= 0.05 * obstacles_.size() && not_increasing == 0 &&
             wrong_frame_id_ == 0,
         "obstacles header.stamp: %ld of %zu not a depth image's stamp (%ld unverifiable: that frame not seen here), %ld "
         "not increasing; %d outputs not in frame world",
         not_depth, obstacles_.size(), unverifiable, not_increasing, wrong_frame_id_);
    const kestrel::Percentiles lat = kestrel::summarize(latency_ms);
    std::printf("info depth stamp -> obstacles received: p50 %.1f ms, p99 %.1f ms, max %.1f ms (%zu frames)\n", lat.p50,
                lat.p99, lat.max, lat.count);

    // Detection against the truth.
    std::map<std::uint32_t, std::optional<std::int64_t>> in_view_since;
    std::map<std::uint32_t, std::vector<double>> turns;  // truth stamps where an agent's velocity reversed
    const auto& truth = truth_.samples();
    for (std::size_t i = 1; i < truth.size(); ++i) {
      for (std::size_t k = 0; k < truth[i].agents.size() && k < truth[i - 1].agents.size(); ++k) {
        const Eigen::Vector3d& v = truth[i].agents[k].velocity_mps;
        if (v.dot(truth[i - 1].agents[k].velocity_mps) < 0.5 * v.squaredNorm())
          turns[truth[i].agents[k].id].push_back(truth[i].stamp_s);
      }
    }
    // CLEAR-MOT matching (evaluation/mot_eval.hpp, as Table I scores): an agent keeps last frame's
    // track while it is within the gate, the rest are paired nearest first, one track per agent.
    // Visible: wholly in view; eligible: in view for >= 1 s (0.6 s is delta + t_h, the rest for the
    // track to settle), scored in the window.
    constexpr double kGate_m = 0.6;
    kestrel::evaluation::MotEvaluator mot(kGate_m);
    long eligible = 0, matched = 0, no_truth = 0, frames_scored = 0, false_frames = 0, false_reports = 0;
    std::vector<double> pos_err, vel_err, vel_err_all;
    std::map<std::uint32_t, std::uint32_t> last_track;
    std::map<std::uint32_t, int> switches;
    long duplicates = 0;  // agent-frames with more than one confirmed dynamic obstacle within the gate
    int switch_lines = 0;
    struct FalseTrack {
      int frames = 0;
      Eigen::Vector3d first, last;
      double nearest_agent_m = 1e9;
    };
    std::map<std::uint32_t, FalseTrack> false_tracks;
    const auto print_obstacles = [](const ObstacleFrame& f) {
      for (const SeenObstacle& o : f.obstacles) {
        std::printf(" [%u%s (%.2f, %.2f, %.2f) v (%.2f, %.2f)]", o.id, o.confirmed_dynamic ? "" : " unconfirmed",
                    o.position.x(), o.position.y(), o.position.z(), o.velocity.x(), o.velocity.y());
      }
      std::printf("\n");
    };
    for (const ObstacleFrame& f : obstacles_) {
      const std::optional<TruthSample> t = truth_at(f.stamp_ns);
      if (!t) {
        no_truth += in_window(f.stamp_ns);
        continue;
      }
      const Eigen::Isometry3d T = T_world_camera(*t);
      const bool scored = in_window(f.stamp_ns);
      frames_scored += scored;
      std::vector<kestrel::evaluation::TruthAgent> agents;
      for (const AgentTruth& a : t->agents) {
        auto& since = in_view_since[a.id];
        const bool visible = in_view(a, T);
        if (!visible) since.reset();
        else if (!since) since = f.stamp_ns;
        const bool counted = visible && scored && seconds(f.stamp_ns - *since) >= 1.0;
        agents.push_back({a.id, a.position_m, a.velocity_mps, visible, counted});
      }
      std::vector<kestrel::evaluation::Hypothesis> reports;
      std::vector<const SeenObstacle*> reported;
      for (const SeenObstacle& o : f.obstacles) {
        if (!o.confirmed_dynamic) continue;
        reports.push_back({o.id, o.position, o.velocity});
        reported.push_back(&o);
      }
      if (scored) {
        kestrel::evaluation::FrameMatch match;
        mot.add_frame(agents, reports, &match);
        for (std::size_t k = 0; k < agents.size(); ++k) {
          const kestrel::evaluation::TruthAgent& a = agents[k];
          if (!a.eligible) continue;
          ++eligible;
          const int h = match.hypothesis_of_agent[k];
          if (h < 0) continue;
          ++matched;
          const SeenObstacle& best = *reported[h];
          const int within_gate = static_cast<int>(std::count_if(reports.begin(), reports.end(), [&](const auto& r) {
            return (r.position - a.position).norm() < kGate_m;
          }));
          if (within_gate > 1 && duplicates++ < 6) {
            std::printf("info   duplicate at +%.2f s: agent %u at (%.2f, %.2f) v (%.2f, %.2f), track %u;", seconds(f.stamp_ns - t0),
                        a.id, a.position.x(), a.position.y(), a.velocity.x(), a.velocity.y(), best.id);
            print_obstacles(f);
          }
          pos_err.push_back((best.position - a.position).norm());
          if (match.switched[k]) {
            ++switches[a.id];
            if (switch_lines++ < 12) {
              std::printf("info   switch at +%.2f s: agent %u at (%.2f, %.2f) v (%.2f, %.2f): track %u -> %u;",
                          seconds(f.stamp_ns - t0), a.id, a.position.x(), a.position.y(), a.velocity.x(), a.velocity.y(),
                          last_track[a.id], best.id);
              print_obstacles(f);
            }
          }
          last_track[a.id] = best.id;
          const auto& tr = turns[a.id];
          auto it = std::upper_bound(tr.begin(), tr.end(), seconds(f.stamp_ns));
          const bool steady = it == tr.begin() || seconds(f.stamp_ns) - *(it - 1) >= 0.6;
          vel_err_all.push_back((best.velocity - a.velocity).norm());
          if (steady) vel_err.push_back((best.velocity - a.velocity).norm());
        }
      }
      if (!scored) continue;
      bool any_false = false;
      for (const SeenObstacle* o : reported) {
        double nearest = 1e9;
        for (const AgentTruth& a : t->agents) nearest = std::min(nearest, (o->position - a.position_m).head<2>().norm());
        if (nearest > 1.0) {
          any_false = true;
          ++false_reports;
          FalseTrack& ft = false_tracks[o->id];
          if (ft.frames++ == 0) ft.first = o->position;
          ft.last = o->position;
          ft.nearest_agent_m = std::min(ft.nearest_agent_m, nearest);
        }
      }
      false_frames += any_false;
    }
    const double recall = eligible > 0 ? static_cast<double>(matched) / eligible : 0.0;
    line(eligible >= 10 * window_s && recall >= o_.min_recall,
         "walkers wholly in view >= 1 s: %ld agent-frames, %ld reported as confirmed dynamic within 0.6 m (recall %.3f, "
         "want >= %.2f); %ld frames without truth",
         eligible, matched, recall, o_.min_recall, no_truth);
    const kestrel::Percentiles pe = kestrel::summarize(pos_err);
    const double p95 = kestrel::percentile(pos_err, 0.95);
    line(!pos_err.empty() && pe.mean <= o_.max_mean_error_m && p95 <= o_.max_p95_error_m,
         "position error: mean %.3f m, median %.3f, p95 %.3f, max %.3f (want mean <= %.2f, p95 <= %.2f)", pe.mean, pe.p50,
         p95, pe.max, o_.max_mean_error_m, o_.max_p95_error_m);
    const kestrel::Percentiles ve = kestrel::summarize(vel_err);
    line(!vel_err.empty() && ve.mean <= o_.max_velocity_error_mps,
         "velocity error >= 0.6 s after a turn: mean %.3f m/s, median %.3f, p90 %.3f over %zu (want mean <= %.2f)", ve.mean,
         ve.p50, kestrel::percentile(vel_err, 0.9), ve.count, o_.max_velocity_error_mps);
    std::printf("info velocity error over every matched frame, turns included: mean %.3f m/s, p90 %.3f\n",
                kestrel::summarize(vel_err_all).mean, kestrel::percentile(vel_err_all, 0.9));
    int total_switches = 0;
    std::string tracks;
    for (const auto& [id, track] : last_track) {
      total_switches += switches[id];
      tracks += " agent " + std::to_string(id) + ": track " + std::to_string(track) + ", " + std::to_string(switches[id]) +
                " switches;";
    }
    // Not judged: a walker reversing instantly at the far end of its lane, away from the camera,
    // briefly votes static and may get a new track (README, "Known limits").
    std::printf("info identity switches: %d;%s\n", total_switches, tracks.c_str());
    std::printf("info agent-frames with a second confirmed dynamic obstacle within 0.6 m: %ld\n", duplicates);
    line(frames_scored > 0 && false_frames <= 0.01 * frames_scored,
         "confirmed dynamic obstacles > 1 m from every walker: in %ld of %ld frames (%ld reports, %zu tracks; want <= 1 %%)",
         false_frames, frames_scored, false_reports, false_tracks.size());
    for (const auto& [id, ft] : false_tracks) {
      std::printf("info   track %u: %d frames from (%.2f, %.2f, %.2f) to (%.2f, %.2f, %.2f), nearest walker %.2f m\n", id,
                  ft.frames, ft.first.x(), ft.first.y(), ft.first.z(), ft.last.x(), ft.last.y(), ft.last.z(),
                  ft.nearest_agent_m);
    }

    // Scans as kestrel-map reads them.
    long n_scans = 0, scan_not_depth = 0, undecodable = 0, origin_off = 0, with_misses = 0, empty_scans = 0;
    double worst_origin = 0.0;
    std::string first_error;
    for (const ScanRecord& s : scans_) {
      scan_not_depth += not_a_depth_stamp(s.stamp_ns);
      if (!in_window(s.stamp_ns)) continue;
      ++n_scans;
      if (!s.decode_error.empty()) {
        ++undecodable;
        if (first_error.empty()) first_error = s.decode_error;
        continue;
      }
      with_misses += s.beyond_range > 0;
      empty_scans += s.points == 0;
      if (auto t = truth_at(s.stamp_ns)) {
        const double d = (s.origin - T_world_camera(*t).translation()).norm();
        worst_origin = std::max(worst_origin, d);
        origin_off += d > 0.05;
      }
    }
    line(n_scans >= 0.95 * n_depth && scan_not_depth == 0 && undecodable == 0,
         "perception/scan for %ld of %ld depth frames; %ld stamps not a depth image's; %ld not decodable by kestrel-map %s",
         n_scans, n_depth, scan_not_depth, undecodable, first_error.c_str());
    line(n_scans > 0 && with_misses == 0 && empty_scans < n_scans,
         "scan points beyond max_range_m of sensor_origin (kestrel-map would not mark them): in %ld of %ld scans", with_misses,
         n_scans);
    line(n_scans > 0 && origin_off == 0, "scan sensor_origin vs the true camera centre: worst %.3f m (want <= 0.05)",
         worst_origin);

    // Perception's own health over the window.
    const auto delta = [&](const char* k) {
      const auto a = c0.find(k);
      return static_cast<long>(c1[k] - (a == c0.end() ? 0 : a->second));
    };
    const long images = delta("images_received");
    const long dropped = delta("frames_dropped") + delta("dropped_unprocessed") + delta("dropped_no_camera_info") +
                         delta("dropped_bad_encoding");
    line(delta("dropped_garbage_depth") == 0 && delta("dropped_image_size_mismatch") == 0 &&
             delta("dropped_bad_encoding") == 0 && images > 0 && dropped <= 0.05 * images,
         "perception health over the window: %ld images, %ld processed, %ld dropped (unprocessed %ld, pose %ld, other %ld)",
         images, delta("frames_processed"), dropped, delta("dropped_unprocessed"),
         delta("dropped_pose_too_new") + delta("dropped_pose_too_old") + delta("dropped_pose_gap") +
             delta("dropped_no_odometry"),
         dropped - delta("dropped_unprocessed"));
    if (!total_p50_.empty()) {
      std::printf("info perception \"total\" per frame: median of the per-second p50 %.2f ms, of p99 %.2f ms, worst p99 "
                  "%.2f ms; thread CPU p50 %.2f ms (%zu health reports)\n",
                  kestrel::percentile(total_p50_, 0.5), kestrel::percentile(total_p99_, 0.5),
                  *std::max_element(total_p99_.begin(), total_p99_.end()),
                  cpu_p50_.empty() ? 0.0 : kestrel::percentile(cpu_p50_, 0.5), total_p50_.size());
    }
    std::fflush(stdout);
    return fail;
  }

  Node& node_;
  Options o_;
  kestrel::PinholeCamera camera_;
  Eigen::Isometry3d T_body_camera_;
  Publisher<kestrel_msgs::msg::VehicleCommand> command_pub_;
  Latest<kestrel_msgs::msg::VehicleStatus> status_;
  std::mutex mutex_;
  std::vector<kestrel_msgs::msg::VehicleCommandAck> acks_;
  std::vector<std::int64_t> depth_stamps_;
  std::vector<ObstacleFrame> obstacles_;
  std::vector<ScanRecord> scans_;
  kestrel::evaluation::TruthTrack truth_;
  std::optional<kestrel_msgs::msg::Health> health_;
  std::int64_t health_received_ns_ = 0;
  bool watching_ = false;
  std::vector<double> total_p50_, total_p99_, cpu_p50_;
  int wrong_frame_id_ = 0;
  std::atomic<std::uint32_t> next_id_{static_cast<std::uint32_t>(::getpid()) * 1000U};
  Subscriber<kestrel_msgs::msg::VehicleCommandAck> ack_sub_;
  Subscriber<sensor_msgs::msg::Image> depth_sub_;
  Subscriber<sensor_msgs::msg::CameraInfo> info_sub_;
  Subscriber<kestrel_msgs::msg::ObstacleArray> obstacles_sub_;
  Subscriber<kestrel_msgs::msg::Scan> scan_sub_;
  Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  Subscriber<kestrel_msgs::msg::Health> health_sub_;
  std::thread thread_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string takeoff = "1.2", duration = "12", recall = "0.95", mean_err = "0.10", p95_err = "0.3", vel_err = "0.3",
              camera = "0.1,0.0,0.0";
  return kestrel::test::run_program(
      argc, argv, "test-perception-check",
      "Judges kestrel-perception's topics against sim/truth (integration test)",
      {{"--takeoff-m", "hover height; 0: stay on the ground (default 1.2)", &takeoff},
       {"--duration", "seconds of depth stamps watched while hovering (default 12)", &duration},
       {"--min-recall", "share of in-view agent-frames reported as dynamic (default 0.95)", &recall},
       {"--max-mean-error-m", "mean position error bound (default 0.10)", &mean_err},
       {"--max-p95-error-m", "95th percentile position error bound (default 0.3)", &p95_err},
       {"--max-velocity-error-mps", "mean steady velocity error bound (default 0.3)", &vel_err},
       {"--camera", "camera optical centre in the body frame x,y,z (default 0.1,0.0,0.0)", &camera}},
      [&](Node& node) {
        Options o;
        o.takeoff_m = kestrel::test::number_flag(takeoff, "--takeoff-m");
        o.duration_s = kestrel::test::number_flag(duration, "--duration");
        o.min_recall = kestrel::test::number_flag(recall, "--min-recall");
        o.max_mean_error_m = kestrel::test::number_flag(mean_err, "--max-mean-error-m");
        o.max_p95_error_m = kestrel::test::number_flag(p95_err, "--max-p95-error-m");
        o.max_velocity_error_mps = kestrel::test::number_flag(vel_err, "--max-velocity-error-mps");
        double x = 0, y = 0, z = 0;
        if (std::sscanf(camera.c_str(), "%lf,%lf,%lf", &x, &y, &z) != 3) throw kestrel::ConfigError("--camera: expected x,y,z");
        o.camera_translation_m = Eigen::Vector3d(x, y, z);
        return std::make_shared<Checker>(node, o);
      });
}
