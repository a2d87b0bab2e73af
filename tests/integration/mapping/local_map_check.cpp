// kestrel-test-local-map-check: reads map/local for the map server's integration test and
// judges it (map server issue, item 4). It waits (up to --timeout s) for a grid that marks a known
// static box (--box-min, --box-max, world m) and sees free space in front of it from --camera,
// then for --settle more grids, and judges every grid from that first one on (each must still
// show it all; the last is printed; at the timeout, the last grid seen):
//   - occupied: >= 90 % of the voxels just inside the box's face towards the camera (the face
//     at the box's lower x, from 0.25 m up, 0.1 m in from its edges);
//   - inflated: every one of those, and the points 0.25 m in front of the face;
//   - free: sample points on the segments from the camera to that face, from 30 % to 80 % of
//     the way: none occupied or inflated, >= 90 % known (observed);
// and the stream from that first grid on: header stamps (the newest scan's) never going back and
// rising. Its rate is printed, not judged (a shared machine): kestrel-bench-stream-rate measures it.
// Prints one ok/FAIL line per check; exits 0 only if all pass.
#include <chrono>
#include <mutex>
#include <cstdio>
#include <optional>
#include <sstream>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel_msgs/msg/LocalMap.h"
#include "map_messages.hpp"
#include "test_program.hpp"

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

struct Options {
  double timeout_s = 60.0;
  int settle = 100;  // grids judged after the first that shows it all (at 20 Hz, 5 s)
  Eigen::Vector3d box_min, box_max, camera;
};

// What a grid shows of the box and the space in front of it.
struct BoxView {
  int face = 0, face_occupied = 0, face_inflated = 0, front_inflated = 0, front = 0;
  int cone = 0, cone_known = 0, cone_blocked = 0;
  bool face_marked() const { return face > 0 && face_occupied >= 0.9 * face; }
  bool inflated() const { return face_inflated == face && front_inflated == front; }
  bool free_in_front() const { return cone > 0 && cone_blocked == 0 && cone_known >= 0.9 * cone; }
  bool all() const { return face_marked() && inflated() && free_in_front(); }
};

class Checker {
 public:
  Checker(runtime::Node& node, Options o)
      : node_(node), o_(o), start_(Clock::now()),
        // On Fast DDS's thread: what is recorded is the stream, not how soon our loop runs.
        sub_(node, topics::local_map,
             runtime::Subscriber<kestrel_msgs::msg::LocalMap>::Callback(
                 [this](const kestrel_msgs::msg::LocalMap& m, const runtime::SampleMeta& meta) { on_map(m, meta); }),
             runtime::SubscriberOptions{runtime::Delivery::Immediate, 0}) {
    node.every(std::chrono::milliseconds(100), [this] { tick(); });
  }

 private:
  double since(Clock::time_point t) const { return std::chrono::duration<double>(Clock::now() - t).count(); }

  void on_map(const kestrel_msgs::msg::LocalMap& m, const runtime::SampleMeta& meta) {
    const BoxView view = look(mapping::msgs::from_msg(m));
    std::lock_guard<std::mutex> lock(mutex_);
    view_ = view;
    if (marked_since_ >= 0 || view.all()) {
      if (marked_since_ < 0) marked_since_ = count_;
      lapses_ += !view.all();
    }
    const int64_t stamp = runtime::to_ns(m.header().stamp());
    if (count_ == 0) first_rx_ns_ = meta.reception_stamp_ns;
    // From the first grid that shows the box (made from scans: before any, kestrel-map stamps a
    // grid with its clock, later than the first scan's depth stamp) the stamps are the newest scan's.
    if (marked_since_ == count_) first_stamp_ns_ = stamp;
    if (marked_since_ >= 0 && count_ > marked_since_ && stamp < last_stamp_ns_) ++stamps_back_;
    last_stamp_ns_ = stamp;
    last_rx_ns_ = meta.reception_stamp_ns;
    ++count_;
  }

  // Until --settle grids have come after the first that showed the box and the free space in
  // front (or the stamps go back, or the timeout), then the verdict.
  void tick() {
    bool any = false, settled = false, went_back = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      any = count_ > 0;
      settled = marked_since_ >= 0 && count_ - marked_since_ > o_.settle;
      went_back = stamps_back_ > 0;
    }
    const bool timed_out = since(start_) > o_.timeout_s;
    if (!any) {
      if (!timed_out) return;
      std::printf("FAIL no map/local within %.0f s\n", o_.timeout_s);
      node_.request_stop(1);
      return;
    }
    if (!settled && !went_back && !timed_out) return;
    if (!settled && !went_back)
      std::printf("FAIL within %.0f s, no %d grids after one showing the box and the free space in front (%d grids)\n",
                  o_.timeout_s, o_.settle, count_);
    node_.request_stop(judge());
  }

  BoxView look(const mapping::LocalGrid& grid) const {
    BoxView v;
    const double res = grid.resolution();
    const double face_x = o_.box_min.x();
    for (double y = o_.box_min.y() + 0.1 + 0.5 * res; y < o_.box_max.y() - 0.1; y += res) {
      for (double z = std::max(o_.box_min.z(), 0.25) + 0.5 * res; z < o_.box_max.z() - 0.1; z += res) {
        const Eigen::Vector3d in_face(face_x + 0.5 * res, y, z);
        ++v.face;
        v.face_occupied += grid.occupied(in_face);
        v.face_inflated += grid.inflated(in_face);
        ++v.front;
        v.front_inflated += grid.inflated(Eigen::Vector3d(face_x - 0.25, y, z));
        for (double s = 0.3; s <= 0.8 + 1e-9; s += 0.1) {
          const Eigen::Vector3d p = o_.camera + s * (Eigen::Vector3d(face_x, y, z) - o_.camera);
          ++v.cone;
          v.cone_known += !grid.unknown(p);
          v.cone_blocked += grid.occupied(p) || grid.inflated(p);
        }
      }
    }
    return v;
  }

  int judge() {
    int fail = 0;
    BoxView v;
    const auto line = [&](bool ok, const std::string& what) {
      std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
      fail |= !ok;
    };
    char buf[256];
    {
      std::lock_guard<std::mutex> lock(mutex_);
      v = view_;
      std::snprintf(buf, sizeof buf, "every grid from the first showing the box and the free space in front (grid %d) shows "
                    "them: %d of %d do not", marked_since_ + 1, lapses_, marked_since_ < 0 ? 0 : count_ - marked_since_);
      line(marked_since_ >= 0 && count_ - marked_since_ > o_.settle && lapses_ == 0, buf);
      const double span = 1e-9 * static_cast<double>(last_rx_ns_ - first_rx_ns_);
      const int judged = marked_since_ < 0 ? 0 : count_ - marked_since_;
      std::snprintf(buf, sizeof buf, "map/local from that grid on: %d grids, header stamps %d times back, rising %.2f s over them",
                    judged, stamps_back_, judged > 0 ? 1e-9 * static_cast<double>(last_stamp_ns_ - first_stamp_ns_) : 0.0);
      line(judged >= 2 && stamps_back_ == 0 && last_stamp_ns_ > first_stamp_ns_, buf);
      std::printf("info map/local arrived at %.2f Hz over %.1f s (printed, not judged)\n", span > 0.0 ? (count_ - 1) / span : 0.0,
                  span);
    }
    std::printf("info the last grid:\n");
    std::snprintf(buf, sizeof buf, "box face occupied: %d of %d voxels (want >= 90%%)", v.face_occupied, v.face);
    line(v.face_marked(), buf);
    std::snprintf(buf, sizeof buf, "box face inflated: %d of %d; 0.25 m in front inflated: %d of %d (want all)",
                  v.face_inflated, v.face, v.front_inflated, v.front);
    line(v.inflated(), buf);
    std::snprintf(buf, sizeof buf, "free space camera -> box: %d of %d samples occupied/inflated (want 0), %d known (want >= 90%%)",
                  v.cone_blocked, v.cone, v.cone_known);
    line(v.free_in_front(), buf);
    std::fflush(stdout);
    return fail;
  }

  runtime::Node& node_;
  Options o_;
  Clock::time_point start_;
  std::mutex mutex_;  // on_map runs on Fast DDS's thread
  int64_t first_rx_ns_ = 0, last_rx_ns_ = 0, first_stamp_ns_ = 0, last_stamp_ns_ = 0;
  int count_ = 0, stamps_back_ = 0;
  int marked_since_ = -1, lapses_ = 0;  // index of the first grid showing it all; later ones that do not
  BoxView view_;                        // of the newest grid
  runtime::Subscriber<kestrel_msgs::msg::LocalMap> sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string timeout = "60", settle = "100", box_min, box_max, camera;
  return kestrel::test::run_program(
      argc, argv, "test-local-map-check",
      "Judges map/local: a known box occupied, free space in front, stamps in order (tests)",
      {{"--timeout", "seconds to wait for a grid showing the box, and --settle more (default 60)", &timeout},
       {"--settle", "grids judged after the first showing the box (default 100)", &settle},
       {"--box-min", "the static box's lower corner x,y,z (m)", &box_min},
       {"--box-max", "its upper corner x,y,z (m)", &box_max},
       {"--camera", "the camera's optical centre x,y,z (m)", &camera}},
      [&](runtime::Node& node) {
        Options o;
        o.timeout_s = kestrel::test::number_flag(timeout, "--timeout");
        o.settle = static_cast<int>(kestrel::test::number_flag(settle, "--settle"));
        o.box_min = parse3(box_min, "--box-min");
        o.box_max = parse3(box_max, "--box-max");
        o.camera = parse3(camera, "--camera");
        return std::make_shared<Checker>(node, o);
      });
}
