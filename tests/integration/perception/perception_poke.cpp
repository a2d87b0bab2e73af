// kestrel-test-perception-poke: feeds a running kestrel-perception good and bad input over DDS and
// judges what it reports on system/health and publishes (perception issue, "Bad input", at the
// process level). The good input: the vehicle at (0, 0, 1) facing +x, odometry at 100 Hz, a
// 200 x 200 px patch of wall 3 m ahead in an 848 x 480 depth image (the rest no return).
// In order:
//   1. 10 good images before any camera_info            -> dropped_no_camera_info
//   2. camera_info from now on; 30 good images           -> processed, obstacles and scans with their stamps
//   3. 4 each: wrong size, short buffer, short step      -> dropped_image_size_mismatch
//              32FC1, big endian, odd step               -> dropped_bad_encoding
//              random depth / all zero                   -> dropped_garbage_depth / dropped_no_depth
//   4. 4 NaN positions and 4 zero quaternions on vehicle/odometry -> odometry_invalid
//   5. 3 images stamped 0.5 s back                       -> dropped_stamp_not_increasing
//   6. odometry paused 0.3 s: 6 images at once ahead of the odometry; the worker waits for the
//      pose of the first, the next ones overwrite each other -> dropped_unprocessed,
//      dropped_pose_too_new; after it resumes, 3 images stamped inside the pause -> dropped_pose_gap
//   7. 3 camera_info with fx = NaN, then 10 good images  -> camera_info_invalid; still processed
//   8. 20 good images                                    -> processed (the process survived it all)
// Then checks every counter (best-effort topics: at least 75 % of what was sent), last_error,
// the Degraded state, the stage timings, and that every output stamp is a sent image's stamp.
// Phases follow each other on conditions, not time: perception's health counting our streams
// before the first image, the camera taken before the good frames, a health report with no new
// image after a phase (it is drained) before the next; the odometry pause of phase 6 is the one
// stimulus timed on purpose (a gap longer than perception's pose gap).
// Prints one ok/FAIL line per check; exits 0 only if all pass.
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/Scan.h"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"
#include "health_topics.hpp"
#include "wait_until.hpp"
#include "test_program.hpp"

using namespace kestrel::runtime;

namespace {

constexpr int kWidth = 848, kHeight = 480;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Kind { kGood, kWrongSize, kShortBuffer, kShortStep, kFloat, kBigEndian, kOddStep, kRandom, kZero };

sensor_msgs::msg::Image make_image(Kind kind, std::int64_t stamp_ns, std::mt19937* rng) {
  sensor_msgs::msg::Image m;
  m.header().stamp(to_time_msg(stamp_ns));
  m.header().frame_id("camera_depth_optical_frame");
  int w = kind == Kind::kWrongSize ? 640 : kWidth;
  m.width(static_cast<std::uint32_t>(w));
  m.height(kHeight);
  m.encoding(kind == Kind::kFloat ? "32FC1" : "16UC1");
  m.is_bigendian(kind == Kind::kBigEndian ? 1 : 0);
  m.step(static_cast<std::uint32_t>(kind == Kind::kOddStep ? 2 * w + 1 : 2 * w));
  std::vector<std::uint16_t> px(static_cast<std::size_t>(w) * kHeight, 0);
  std::uniform_int_distribution<int> depth(300, 5000);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < w; ++u) {
      std::uint16_t d = 0;
      if (kind == Kind::kRandom) {
        d = static_cast<std::uint16_t>(depth(*rng));
      } else if (kind != Kind::kZero && u >= 324 && u < 524 && v >= 140 && v < 340) {
        d = 3000;
      }
      px[static_cast<std::size_t>(v) * w + u] = d;
    }
  }
  std::vector<std::uint8_t>& data = m.data();
  data.resize(2 * px.size());
  std::memcpy(data.data(), px.data(), data.size());
  if (kind == Kind::kShortBuffer) data.resize(1000);
  if (kind == Kind::kShortStep) m.step(800);  // less than 2 bytes per pixel of a row
  if (kind == Kind::kOddStep) data.resize(static_cast<std::size_t>(m.step()) * kHeight);
  return m;
}

sensor_msgs::msg::CameraInfo camera_info(std::int64_t stamp_ns, double fx) {
  sensor_msgs::msg::CameraInfo c;
  c.header().stamp(to_time_msg(stamp_ns));
  c.width(kWidth);
  c.height(kHeight);
  c.distortion_model("plumb_bob");
  c.k({fx, 0, 424, 0, 426, 240, 0, 0, 1});
  return c;
}

class Poke {
 public:
  explicit Poke(Node& node)
      : node_(node),
        image_pub_(node, kestrel::topics::depth_image),
        info_pub_(node, kestrel::topics::depth_camera_info),
        odom_pub_(node, kestrel::topics::odometry),
        obstacles_sub_(node, kestrel::topics::perception_obstacles,
                       Subscriber<kestrel_msgs::msg::ObstacleArray>::Callback(
                           [this](const kestrel_msgs::msg::ObstacleArray& m, const SampleMeta&) {
                             std::lock_guard<std::mutex> l(mutex_);
                             obstacle_stamps_.push_back(to_ns(m.header().stamp()));
                           }),
                       SubscriberOptions{Delivery::Immediate, 0}),
        scan_sub_(node, kestrel::topics::perception_scan,
                  Subscriber<kestrel_msgs::msg::Scan>::Callback([this](const kestrel_msgs::msg::Scan& m, const SampleMeta&) {
                    std::lock_guard<std::mutex> l(mutex_);
                    scan_stamps_.push_back(to_ns(m.header().stamp()));
                    scan_points_ += m.cloud().width();
                  }),
                  SubscriberOptions{Delivery::Immediate, 0}),
        health_sub_(node, kestrel::topics::health,
                    Subscriber<kestrel_msgs::msg::Health>::Callback([this](const kestrel_msgs::msg::Health& h, const SampleMeta&) {
                      if (h.component_name() != "perception") return;
                      std::lock_guard<std::mutex> l(mutex_);
                      if (health_) previous_health_ = health_;
                      health_ = h;
                      ++health_reports_;
                      for (const auto& t : h.timings())
                        if (t.samples() > 0) timings_seen_.insert(t.name());
                    }),
                    SubscriberOptions{Delivery::Immediate, 0}) {
    odom_thread_ = std::thread([this] { odometry_loop(); });
    thread_ = std::thread([this] {
      int code = 1;
      try {
        code = run();
      } catch (const std::exception& e) {
        std::printf("FAIL %s\n", e.what());
      }
      std::fflush(stdout);
      node_.request_stop(code);
    });
  }
  ~Poke() {
    if (thread_.joinable()) thread_.join();
    stop_ = true;
    if (odom_thread_.joinable()) odom_thread_.join();
  }

 private:
  void odometry_loop() {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // 100 Hz, like the bridge
      if (pause_odometry_) {
        odometry_paused_ = true;
        continue;
      }
      odometry_paused_ = false;
      nav_msgs::msg::Odometry o;
      o.header().stamp(to_time_msg(now_ns()));
      o.header().frame_id("world");
      o.child_frame_id("base_link");
      geometry_msgs::msg::Point p;
      p.x(0.0), p.y(0.0), p.z(1.0);
      geometry_msgs::msg::Quaternion q;
      q.w(1.0), q.x(0.0), q.y(0.0), q.z(0.0);
      if (nan_positions_ > 0) {
        --nan_positions_;
        p.x(kNaN);
      } else if (zero_quaternions_ > 0) {
        --zero_quaternions_;
        q.w(0.0);
      }
      o.pose().pose().position(p);
      o.pose().pose().orientation(q);
      odom_pub_.publish(o);
      ++odometry_sent_;
    }
  }

  // Sends one image stamped `stamp_ns` (now if 0); with camera_info unless told not to.
  std::int64_t send(Kind kind, std::int64_t stamp_ns = 0) {
    if (stamp_ns == 0) stamp_ns = now_ns() - 5'000'000;  // as a camera: exposure a little before sending
    image_pub_.publish(make_image(kind, stamp_ns, &rng_));
    if (send_info_) info_pub_.publish(camera_info(stamp_ns, info_fx_));
    if (kind == Kind::kGood) sent_good_.insert(stamp_ns);
    sent_.insert(stamp_ns);
    last_sent_ns_ = now_ns();
    return stamp_ns;
  }
  // A camera's stream: one image every period_ms (the pace of the input, not a synchronisation).
  void send_series(Kind kind, int n, int period_ms = 50) {
    for (int i = 0; i < n; ++i) {
      send(kind);
      std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
    }
  }
  std::uint64_t counter_in(const std::optional<kestrel_msgs::msg::Health>& h, const std::string& name) {
    if (h)
      for (const auto& k : h->counters())
        if (k.name() == name) return k.value();
    return 0;
  }
  std::map<std::string, std::uint64_t> counters() {
    std::map<std::string, std::uint64_t> c;
    std::lock_guard<std::mutex> l(mutex_);
    if (health_)
      for (const auto& k : health_->counters()) c[k.name()] = k.value();
    return c;
  }
  bool wait(const std::function<bool()>& pred, double timeout_s, const std::string& what) {
    return kestrel::test::wait_until(node_, pred, timeout_s, what);
  }
  // The phase is drained: a health report made after our last image that counts no image more
  // than the report before it (everything sent has arrived and been handed on; the worker had a
  // whole report period to finish it).
  bool drained() {
    const std::int64_t after = last_sent_ns_;
    return wait([&] {
      std::lock_guard<std::mutex> l(mutex_);
      return health_ && previous_health_ && to_ns(previous_health_->header().stamp()) > after &&
             counter_in(health_, "images_received") == counter_in(previous_health_, "images_received");
    }, 10.0, "perception to receive no more images (a quiet health report after the phase)");
  }
  // Perception's health counts samples on `topic` (its reader has matched ours and data came).
  bool receives(const std::string& topic) {
    std::lock_guard<std::mutex> l(mutex_);
    return health_ && kestrel::test::receives_all(*health_, {topic});
  }
  int run() {
    int fail = 0;
    const auto line = [&](bool ok, const std::string& what) {
      std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
      std::fflush(stdout);
      fail |= !ok;
    };
    if (!wait([&] { return image_pub_.matched_subscribers() > 0 && info_pub_.matched_subscribers() > 0 &&
                           odom_pub_.matched_subscribers() > 0 && counters().count("frames_processed") > 0; },
              20.0, "kestrel-perception's subscriptions and health")) {
      line(false, "kestrel-perception's subscriptions and health did not appear within 20 s");
      return 1;
    }
    // Discovery both ways: perception's health counts our odometry, and a first image (no
    // camera_info yet: one more for phase 1's count) once its reader has matched ours.
    send_info_ = false;
    if (!wait([&] { return receives(kestrel::topics::odometry.info.name); }, 20.0, "perception to count vehicle/odometry") ||
        !wait([&] {
          if (now_ns() - last_sent_ns_ > 100'000'000) send(Kind::kGood);  // a probe every 0.1 s
          return receives(kestrel::topics::depth_image.info.name);
        }, 20.0, "perception to count a depth image")) {
      line(false, "kestrel-perception does not receive our odometry and images");
      return 1;
    }

    // 1. Images before any camera_info.
    send_series(Kind::kGood, 10);
    sent_good_.clear();  // not processable: no intrinsics yet
    // 2. Good frames, once perception has taken the camera.
    send_info_ = true;
    info_pub_.publish(camera_info(now_ns(), 426.0));
    if (!wait([&] { return counters()["camera_info_changes"] > 0; }, 10.0, "perception to take the camera_info")) {
      line(false, "camera_info not taken");
      return 1;
    }
    send_series(Kind::kGood, 30);
    if (!drained()) return 1;
    // 3. Corrupt images, each kind four times.
    for (Kind k : {Kind::kWrongSize, Kind::kShortBuffer, Kind::kShortStep, Kind::kFloat, Kind::kBigEndian, Kind::kOddStep,
                   Kind::kRandom, Kind::kZero}) {
      send_series(k, 4);
    }
    send_series(Kind::kGood, 5);
    // 4. NaN odometry.
    nan_positions_ = 4;
    zero_quaternions_ = 4;
    if (!wait([&] { return nan_positions_ == 0 && zero_quaternions_ == 0; }, 5.0, "the bad odometry to be sent")) return 1;
    send_series(Kind::kGood, 5);
    if (!drained()) return 1;
    // 5. Stamps going backwards: 0.5 s before the newest image sent (less than frame.time_reset_s,
    // so not a clock reset; from the last stamp, not the clock: the phase waited for a drain).
    const std::int64_t back = *sent_.rbegin() - 500'000'000;
    for (int i = 0; i < 3; ++i) {
      send(Kind::kGood, back + i * 10'000'000);
      sent_good_.erase(back + i * 10'000'000);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!drained()) return 1;
    // 6. An odometry pause: frames ahead of the odometry overwrite each other, then frames in the gap.
    // The burst is made first so it goes out well within the worker's 50 ms wait.
    pause_odometry_ = true;
    if (!wait([&] { return odometry_paused_.load(); }, 5.0, "the odometry to pause")) return 1;
    const std::int64_t pause_ns = now_ns();
    std::vector<sensor_msgs::msg::Image> burst;
    for (int i = 0; i < 6; ++i) burst.push_back(make_image(Kind::kGood, pause_ns + i * 5'000'000, &rng_));
    for (const auto& image : burst) {
      image_pub_.publish(image);
      info_pub_.publish(camera_info(to_ns(image.header().stamp()), info_fx_));
      sent_.insert(to_ns(image.header().stamp()));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the stimulus: a 0.3 s gap in the odometry
    const std::uint64_t sent_before_resume = odometry_sent_;
    pause_odometry_ = false;
    // Odometry flows again (it closes the gap) before the images stamped inside it are sent.
    if (!wait([&] { return odometry_sent_ >= sent_before_resume + 3; }, 5.0, "the odometry to resume")) return 1;
    for (int i = 0; i < 3; ++i) {
      const std::int64_t s = send(Kind::kGood, pause_ns + 100'000'000 + i * 50'000'000);
      sent_good_.erase(s);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!drained()) return 1;
    // 7. Unusable intrinsics: ignored, the last good ones stay in use. The good frames follow once
    // perception has refused one (its report then also counts every frame processed before).
    send_info_ = false;
    for (int i = 0; i < 3; ++i) {
      info_pub_.publish(camera_info(now_ns(), kNaN));
      std::this_thread::sleep_for(std::chrono::milliseconds(30));  // the pace of a camera_info stream
    }
    if (!wait([&] { return counters()["camera_info_invalid"] > 0; }, 10.0, "perception to refuse the camera_info")) return 1;
    const std::uint64_t processed_before_7 = counters()["frames_processed"];
    send_series(Kind::kGood, 10);
    send_info_ = true;
    // 8. The process goes on.
    send_series(Kind::kGood, 20);
    // Two fresh health reports after the last frame.
    std::uint64_t reports = 0;
    {
      std::lock_guard<std::mutex> l(mutex_);
      reports = health_reports_;
    }
    if (!wait([&] {
          std::lock_guard<std::mutex> l(mutex_);
          return health_reports_ >= reports + 2;
        }, 5.0, "two health reports after the last frame")) {
      line(false, "perception's health reports stopped");
      return 1;
    }

    auto c = counters();
    const auto at_least = [&](const char* name, double want) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s = %llu (want >= %.0f)", name, static_cast<unsigned long long>(c[name]), want);
      line(static_cast<double>(c[name]) >= want, buf);
    };
    at_least("dropped_no_camera_info", 0.75 * 10);
    at_least("dropped_image_size_mismatch", 0.75 * 12);
    at_least("dropped_bad_encoding", 0.75 * 12);
    at_least("dropped_garbage_depth", 0.75 * 4);
    at_least("dropped_no_depth", 0.75 * 4);
    at_least("odometry_invalid", 0.75 * 8);
    at_least("dropped_stamp_not_increasing", 0.75 * 3);
    at_least("dropped_unprocessed", 2);  // 6 sent while the worker waited: at least 3 overwritten, if none lost
    at_least("dropped_pose_too_new", 1);
    at_least("dropped_pose_gap", 0.75 * 3);
    at_least("camera_info_invalid", 0.75 * 3);
    std::size_t good = sent_good_.size();
    at_least("frames_processed", 0.75 * static_cast<double>(good));
    {
      // Phases 7 and 8 sent 30 good frames, the first 10 with unusable intrinsics as the latest camera_info.
      const std::uint64_t more = c["frames_processed"] - processed_before_7;
      line(more >= 22, "frames processed after the unusable camera_info: " + std::to_string(more) + " (want >= 22 of 30)");
    }

    std::lock_guard<std::mutex> l(mutex_);
    long foreign = 0, good_answered = 0;
    for (std::int64_t s : obstacle_stamps_) foreign += sent_.count(s) == 0;
    for (std::int64_t s : obstacle_stamps_) good_answered += sent_good_.count(s);
    long scan_foreign = 0;
    for (std::int64_t s : scan_stamps_) scan_foreign += sent_.count(s) == 0;
    {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "outputs: %zu obstacle lists, %zu scans (%llu points); %ld + %ld stamps not a sent image's; %ld of %zu "
                    "good frames answered (want >= 75 %%); no output for a bad frame",
                    obstacle_stamps_.size(), scan_stamps_.size(), static_cast<unsigned long long>(scan_points_), foreign,
                    scan_foreign, good_answered, good);
      line(foreign == 0 && scan_foreign == 0 && good_answered >= 0.75 * static_cast<double>(good) &&
               static_cast<std::size_t>(good_answered) == obstacle_stamps_.size() && scan_points_ > 0,
           buf);
    }
    line(health_ && !health_->last_error().empty() && health_->state() == kestrel_msgs::msg::Health_Constants::STATE_DEGRADED,
         "health: state " + std::to_string(health_ ? health_->state() : 255) + " (want degraded), last_error '" +
             (health_ ? health_->last_error() : "") + "'");
    const std::set<std::string>& timings = timings_seen_;
    std::string missing;
    for (const char* name : {"project", "filter", "cluster", "track", "classify", "output", "publish", "total"})
      if (!timings.count(name)) missing += std::string(" ") + name;
    line(missing.empty(), "stage timings in health (project filter cluster track classify output publish total); missing:" +
                              (missing.empty() ? std::string(" none") : missing));
    return fail;
  }

  Node& node_;
  Publisher<sensor_msgs::msg::Image> image_pub_;
  Publisher<sensor_msgs::msg::CameraInfo> info_pub_;
  Publisher<nav_msgs::msg::Odometry> odom_pub_;
  std::mt19937 rng_{12345};
  bool send_info_ = true;
  double info_fx_ = 426.0;
  std::set<std::int64_t> sent_, sent_good_;
  std::atomic<bool> stop_{false}, pause_odometry_{false}, odometry_paused_{false};
  std::atomic<std::uint64_t> odometry_sent_{0};
  std::atomic<std::int64_t> last_sent_ns_{0};
  std::atomic<int> nan_positions_{0}, zero_quaternions_{0};
  std::mutex mutex_;
  std::vector<std::int64_t> obstacle_stamps_, scan_stamps_;
  std::uint64_t scan_points_ = 0;
  std::optional<kestrel_msgs::msg::Health> health_, previous_health_;  // the newest report, the one before
  std::uint64_t health_reports_ = 0;
  std::set<std::string> timings_seen_;  // timings with samples in any report
  Subscriber<kestrel_msgs::msg::ObstacleArray> obstacles_sub_;
  Subscriber<kestrel_msgs::msg::Scan> scan_sub_;
  Subscriber<kestrel_msgs::msg::Health> health_sub_;
  std::thread odom_thread_, thread_;
};

}  // namespace

int main(int argc, char** argv) {
  return kestrel::test::run_program(
      argc, argv, "test-perception-poke",
      "Feeds kestrel-perception bad input and judges its health (integration test)",
      {},
      [](Node& node) { return std::make_shared<Poke>(node); });
}
