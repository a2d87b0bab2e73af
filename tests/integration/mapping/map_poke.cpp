// kestrel-test-map-poke: feeds a running kestrel-map good and bad input over DDS and judges what
// it reports on system/health and map/local (map server issue, item 5: bad input at the
// process level). A wall of points 3 m ahead of a sensor at (0, 0, 1), one at each voxel centre
// of the wall, is the good input.
//   --mode feed (default): 30 good scans; 5 scans with NaN points; 3 malformed clouds (no z
//     field); SAVE to an unwritable path; SAVE to --save-path. Then checks: health counters
//     (points_invalid, scans_malformed, save_errors, saves), last_error naming the unwritable
//     path, the saved file, and map/local still arriving with the wall occupied (nothing lost).
//   --mode prior: map/local shows the wall occupied with no scan sent (the prior .bt was loaded).
// Each phase starts on a condition seen on kestrel-map's topics (its health reports and counters,
// a new map/local), never after a fixed time; 60 s in all bound a broken run.
// Prints one ok/FAIL line per check; exits 0 only if all pass.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/LocalMap.h"
#include "kestrel_msgs/msg/MapCommand.h"
#include "kestrel_msgs/msg/Scan.h"
#include "map_messages.hpp"
#include "test_program.hpp"

namespace {

using namespace kestrel;
using Clock = std::chrono::steady_clock;

constexpr const char* kUnwritable = "/nonexistent-kestrel-dir/map.bt";
const Eigen::Vector3d kOrigin(0.0, 0.0, 1.0);
const Eigen::Vector3d kWallPoint(3.05, 0.05, 1.05);  // a voxel centre on the wall

mapping::Scan wall_scan(std::uint32_t frame, int nan_points) {
  mapping::Scan s;
  s.frame_index = frame;
  s.stamp_s = runtime::now_s();
  s.sensor_origin_m = kOrigin;
  s.max_range_m = 10.0;
  // One point at each voxel centre of the wall x in [3.0, 3.1), y in [-1, 1], z in [0.5, 1.5].
  for (int iy = -10; iy < 10; ++iy)
    for (int iz = 5; iz < 15; ++iz) s.points_m.emplace_back(3.05f, 0.1f * iy + 0.05f, 0.1f * iz + 0.05f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < nan_points; ++i) s.points_m.emplace_back(nan, 0.0f, 1.0f);
  return s;
}

class Poke {
 public:
  Poke(runtime::Node& node, bool prior_mode, std::string save_path)
      : node_(node), prior_mode_(prior_mode), save_path_(std::move(save_path)), start_(Clock::now()),
        scan_pub_(node, topics::perception_scan), command_pub_(node, topics::map_command),
        map_sub_(node, topics::local_map, [this](const kestrel_msgs::msg::LocalMap& m) { on_map(m); }),
        health_sub_(node, topics::health, [this](const kestrel_msgs::msg::Health& h) {
          if (h.component_name() != "map") return;
          health_ = h;
          ++reports_;
        }) {
    node.every(std::chrono::milliseconds(33), [this] { tick(); });
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  void next_phase() {
    ++phase_;
    sent_ = 0;
    phase_maps_ = maps_;
  }
  void check(bool ok, const std::string& what) {
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    std::fflush(stdout);
    fail_ |= !ok;
  }
  std::uint64_t counter(const std::string& name) const {
    if (!health_) return 0;
    for (const auto& c : health_->counters()) {
      if (c.name() == name) return c.value();
    }
    return 0;
  }
  void on_map(const kestrel_msgs::msg::LocalMap& m) {
    ++maps_;
    last_map_ = m;
  }
  bool wall_occupied(bool explain = true) const {
    if (!last_map_) return false;
    const mapping::LocalGrid g = mapping::msgs::from_msg(*last_map_);
    if (g.occupied(kWallPoint)) return true;
    if (!explain) return false;
    std::size_t occupied = 0;
    for (std::uint8_t b : g.occupied_bits()) occupied += static_cast<std::size_t>(__builtin_popcount(b));
    std::printf("     map/local: origin (%.2f, %.2f, %.2f), %zu voxels occupied, (%.2f, %.2f, %.2f): %s\n",
                g.origin().x(), g.origin().y(), g.origin().z(), occupied, kWallPoint.x(), kWallPoint.y(),
                kWallPoint.z(), g.unknown(kWallPoint) ? "unknown" : "free");
    return false;
  }
  void send_scan(const mapping::Scan& s) {
    kestrel_msgs::msg::Scan msg;
    mapping::msgs::to_msg(s, &msg);
    scan_pub_.publish(msg);
  }
  void send_command(std::uint8_t command, const std::string& path) {
    kestrel_msgs::msg::MapCommand c;
    c.header().stamp(runtime::to_time_msg(runtime::now_s()));
    c.command(command);
    c.path(path);
    command_pub_.publish(c);
  }

  void tick() {
    if (elapsed() > 60.0) {
      check(false, "timed out after 60 s in phase " + std::to_string(phase_));
      if (phase_ == 6) judge();  // say what did not come
      node_.request_stop(1);
      return;
    }
    switch (phase_) {
      case 0:  // wait for kestrel-map: its map/local arrives and our scans are matched
        if (maps_ > 0 && scan_pub_.matched_subscribers() > 0 && command_pub_.matched_subscribers() > 0) next_phase();
        break;
      case 1:
        if (prior_mode_) {  // until a map/local shows the prior's wall (or the timeout says it never did)
          if (wall_occupied(false)) {
            check(true, "the prior map's wall is occupied in map/local with no scan sent");
            node_.request_stop(fail_);
          }
          break;
        }
        send_scan(wall_scan(frame_++, 0));
        if (++sent_ == 30) next_phase();
        break;
      case 2:  // NaN points
        send_scan(wall_scan(frame_++, 50));
        if (++sent_ == 5) next_phase();
        break;
      case 3: {  // malformed: no z field
        mapping::Scan s = wall_scan(frame_++, 0);
        kestrel_msgs::msg::Scan msg;
        mapping::msgs::to_msg(s, &msg);
        msg.cloud().fields().erase(msg.cloud().fields().begin() + 2);
        scan_pub_.publish(msg);
        if (++sent_ == 3) next_phase();
        break;
      }
      case 4:
        // Data errors become last_error at most once a second: SAVE where nothing can be written
        // once a report has counted the 3 malformed clouds and the next report has come (>= 1 s
        // after that error was reported), so the SAVE's error is the one reported.
        if (counter("scans_malformed") >= 3 && malformed_report_ == 0) malformed_report_ = reports_;
        if (malformed_report_ > 0 && reports_ > malformed_report_) {
          send_command(kestrel_msgs::msg::MapCommand_Constants::SAVE, kUnwritable);
          next_phase();
        }
        break;
      case 5:  // the unwritable SAVE has failed: the good one
        if (counter("save_errors") >= 1) {
          std::filesystem::remove(save_path_);
          send_command(kestrel_msgs::msg::MapCommand_Constants::SAVE, save_path_);
          next_phase();
        }
        break;
      case 6:  // the good SAVE counted, and a map/local made since
        if (counter("saves") >= 1 && maps_ > phase_maps_) {
          judge();
          node_.request_stop(fail_);
        }
        break;
    }
  }

  void judge() {
    check(health_.has_value(), "system/health of map received");
    char buf[320];
    std::snprintf(buf, sizeof buf, "scans %llu (want >= 35), points_invalid %llu (want >= 250)",
                  (unsigned long long)counter("scans"), (unsigned long long)counter("points_invalid"));
    check(counter("scans") >= 35 && counter("points_invalid") >= 250, buf);
    std::snprintf(buf, sizeof buf, "scans_malformed %llu (want 3)", (unsigned long long)counter("scans_malformed"));
    check(counter("scans_malformed") == 3, buf);
    std::snprintf(buf, sizeof buf, "save_errors %llu (want 1), saves %llu (want 1)",
                  (unsigned long long)counter("save_errors"), (unsigned long long)counter("saves"));
    check(counter("save_errors") == 1 && counter("saves") == 1, buf);
    const std::string err = health_ ? health_->last_error() : "";
    check(err.find(kUnwritable) != std::string::npos, "last_error names the unwritable path: \"" + err + "\"");
    check(std::filesystem::exists(save_path_) && std::filesystem::file_size(save_path_) > 0,
          "SAVE wrote " + save_path_);
    check(maps_ > phase_maps_ && wall_occupied(), "map/local still arrives and the wall is occupied (nothing lost)");
  }

  runtime::Node& node_;
  bool prior_mode_;
  std::string save_path_;
  Clock::time_point start_;
  runtime::Publisher<kestrel_msgs::msg::Scan> scan_pub_;
  runtime::Publisher<kestrel_msgs::msg::MapCommand> command_pub_;
  runtime::Subscriber<kestrel_msgs::msg::LocalMap> map_sub_;
  runtime::Subscriber<kestrel_msgs::msg::Health> health_sub_;
  std::optional<kestrel_msgs::msg::Health> health_;
  std::optional<kestrel_msgs::msg::LocalMap> last_map_;
  int phase_ = 0, sent_ = 0, maps_ = 0, fail_ = 0;
  int reports_ = 0, phase_maps_ = 0;  // map health reports received; maps received when the phase began
  int malformed_report_ = 0;                              // the report that first counted the malformed clouds
  std::uint32_t frame_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string mode = "feed", save_path = "/tmp/kestrel-map-poke.bt";
  return kestrel::test::run_program(
      argc, argv, "test-map-poke",
      "Feeds kestrel-map good and bad input and judges its health (tests)",
      {{"--mode", "feed (default) or prior", &mode},
       {"--save-path", "where the good SAVE writes", &save_path}},
      [&](runtime::Node& node) {
        if (mode != "feed" && mode != "prior") throw ConfigError("--mode " + mode + ": expected feed or prior");
        return std::make_shared<Poke>(node, mode == "prior", save_path);
      });
}
