// kestrel-test-local-map-check: reads map/local for the map server's integration test and
// judges it (map server issue, item 4): the rate over --duration seconds (after --warmup) must
// be --rate +/- --rate-tolerance Hz, and the last grid must mark a known static box
// (--box-min, --box-max, world m) and see free space in front of it from --camera:
//   - occupied: >= 90 % of the voxels just inside the box's face towards the camera (the face
//     at the box's lower x, from 0.25 m up, 0.1 m in from its edges);
//   - inflated: every one of those, and the points 0.25 m in front of the face;
//   - free: sample points on the segments from the camera to that face, from 30 % to 80 % of
//     the way: none occupied or inflated, >= 90 % known (observed).
// Prints one ok/FAIL line per check; exits 0 only if all pass.
#include <chrono>
#include <mutex>
#include <cstdio>
#include <optional>
#include <sstream>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel_msgs/msg/LocalMap.h"
#include "map_messages.hpp"

namespace {

using namespace kestrel;
using Clock = std::chrono::steady_clock;

Eigen::Vector3d parse3(const std::string& s, const char* flag) {
  std::stringstream ss(s);
  Eigen::Vector3d v;
  char c1 = 0, c2 = 0;
  if (!(ss >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',') {
    throw ConfigError(std::string(flag) + " " + s + ": expected x,y,z");
  }
  return v;
}

double parse_double(const std::string& s, const char* flag) {
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    throw ConfigError(std::string(flag) + " " + s + ": expected a number");
  }
}

struct Options {
  double duration_s = 6.0, warmup_s = 2.0, timeout_s = 60.0, rate_hz = 20.0, rate_tolerance_hz = 2.0;
  Eigen::Vector3d box_min, box_max, camera;
};

class Checker {
 public:
  Checker(runtime::Node& node, Options o)
      : node_(node), o_(o), start_(Clock::now()),
        // On Fast DDS's thread: what is measured is the stream, not how soon our loop runs.
        sub_(node, topics::local_map,
             runtime::Subscriber<kestrel_msgs::msg::LocalMap>::Callback(
                 [this](const kestrel_msgs::msg::LocalMap& m, const runtime::SampleMeta& meta) { on_map(m, meta); }),
             runtime::SubscriberOptions{runtime::Delivery::Immediate, 0}) {
    node.every(std::chrono::milliseconds(100), [this] { tick(); });
  }

 private:
  double since(Clock::time_point t) const { return std::chrono::duration<double>(Clock::now() - t).count(); }

  // Reception and source stamps (ns): the rate is judged on arrivals; the writer's own rate is
  // printed beside it.
  void on_map(const kestrel_msgs::msg::LocalMap& m, const runtime::SampleMeta& meta) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!first_) first_ = Clock::now();
    if (since(*first_) >= o_.warmup_s) {
      if (!window_start_) window_start_ = Clock::now();
      if (since(*window_start_) <= o_.duration_s) {
        if (count_ == 0) {
          first_rx_ns_ = meta.reception_stamp_ns;
          first_tx_ns_ = meta.source_stamp_ns;
        }
        last_rx_ns_ = meta.reception_stamp_ns;
        last_tx_ns_ = meta.source_stamp_ns;
        ++count_;
      }
    }
    last_ = m;
  }

  void tick() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!first_ && since(start_) > o_.timeout_s) {
      std::printf("FAIL no map/local within %.0f s\n", o_.timeout_s);
      node_.request_stop(1);
      return;
    }
    if (window_start_ && since(*window_start_) > o_.duration_s + 0.2) node_.request_stop(judge());
  }

  int judge() {
    int fail = 0;
    const double span = 1e-9 * static_cast<double>(last_rx_ns_ - first_rx_ns_);
    const double rate = span > 0.0 ? (count_ - 1) / span : 0.0;
    const double tx_span = 1e-9 * static_cast<double>(last_tx_ns_ - first_tx_ns_);
    const bool rate_ok = std::abs(rate - o_.rate_hz) <= o_.rate_tolerance_hz;
    std::printf("%s map/local arrives at %.2f Hz over %.1f s (%d messages; want %.0f +/- %.0f Hz); written at %.2f Hz\n",
                rate_ok ? "ok  " : "FAIL", rate, span, count_, o_.rate_hz, o_.rate_tolerance_hz,
                tx_span > 0.0 ? (count_ - 1) / tx_span : 0.0);
    fail |= !rate_ok;

    mapping::LocalGrid grid = mapping::msgs::from_msg(*last_);
    const double res = grid.resolution();
    int face = 0, face_occupied = 0, face_inflated = 0, front_inflated = 0, front = 0;
    int cone = 0, cone_known = 0, cone_blocked = 0;
    const double face_x = o_.box_min.x();
    for (double y = o_.box_min.y() + 0.1 + 0.5 * res; y < o_.box_max.y() - 0.1; y += res) {
      for (double z = std::max(o_.box_min.z(), 0.25) + 0.5 * res; z < o_.box_max.z() - 0.1; z += res) {
        const Eigen::Vector3d in_face(face_x + 0.5 * res, y, z);
        ++face;
        face_occupied += grid.occupied(in_face);
        face_inflated += grid.inflated(in_face);
        ++front;
        front_inflated += grid.inflated(Eigen::Vector3d(face_x - 0.25, y, z));
        for (double s = 0.3; s <= 0.8 + 1e-9; s += 0.1) {
          const Eigen::Vector3d p = o_.camera + s * (Eigen::Vector3d(face_x, y, z) - o_.camera);
          ++cone;
          cone_known += !grid.unknown(p);
          cone_blocked += grid.occupied(p) || grid.inflated(p);
        }
      }
    }
    const auto line = [&](bool ok, const std::string& what) {
      std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
      fail |= !ok;
    };
    char buf[256];
    std::snprintf(buf, sizeof buf, "box face occupied: %d of %d voxels (want >= 90%%)", face_occupied, face);
    line(face > 0 && face_occupied >= 0.9 * face, buf);
    std::snprintf(buf, sizeof buf, "box face inflated: %d of %d; 0.25 m in front inflated: %d of %d (want all)",
                  face_inflated, face, front_inflated, front);
    line(face_inflated == face && front_inflated == front, buf);
    std::snprintf(buf, sizeof buf, "free space camera -> box: %d of %d samples occupied/inflated (want 0), %d known (want >= 90%%)",
                  cone_blocked, cone, cone_known);
    line(cone > 0 && cone_blocked == 0 && cone_known >= 0.9 * cone, buf);
    std::fflush(stdout);
    return fail;
  }

  runtime::Node& node_;
  Options o_;
  Clock::time_point start_;
  std::mutex mutex_;  // on_map runs on Fast DDS's thread
  std::optional<Clock::time_point> first_, window_start_;
  int64_t first_rx_ns_ = 0, last_rx_ns_ = 0, first_tx_ns_ = 0, last_tx_ns_ = 0;
  int count_ = 0;
  std::optional<kestrel_msgs::msg::LocalMap> last_;
  runtime::Subscriber<kestrel_msgs::msg::LocalMap> sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string duration = "6", warmup = "2", box_min, box_max, camera, rate = "20";
  runtime::ComponentSpec spec{
      "test-local-map-check", "Judges map/local: rate, a known box occupied, free space in front (tests)",
      [&](runtime::Node& node, const Config&) {
        Options o;
        o.duration_s = parse_double(duration, "--duration");
        o.warmup_s = parse_double(warmup, "--warmup");
        o.rate_hz = parse_double(rate, "--rate");
        o.box_min = parse3(box_min, "--box-min");
        o.box_max = parse3(box_max, "--box-max");
        o.camera = parse3(camera, "--camera");
        return std::make_shared<Checker>(node, o);
      },
      false,
      {{"--duration", "seconds over which the rate is measured (default 6)", &duration},
       {"--warmup", "seconds after the first map/local before measuring (default 2)", &warmup},
       {"--rate", "expected rate, Hz (default 20; tolerance 2)", &rate},
       {"--box-min", "the static box's lower corner x,y,z (m)", &box_min},
       {"--box-max", "its upper corner x,y,z (m)", &box_max},
       {"--camera", "the camera's optical centre x,y,z (m)", &camera}},
      "kestrel-test-local-map-check"};
  return runtime::run_component(argc, argv, spec);
}
