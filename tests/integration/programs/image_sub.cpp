// kestrel-test-image-sub: receives the frames kestrel-test-image-pub sends, rebuilds each one
// from its index and compares every byte and the checksum, measures latency (receive time
// minus the stamp), and exits 0 only if all expected frames arrived intact.
// Verification (rebuilding 814 KB per frame) runs on the loop thread, not on Fast DDS's
// listener thread, with a queue deep enough for every frame: what is measured is the
// transport, not this program's own slowness on a loaded machine.
// Its health counts image_publishers_matched: kestrel-test-image-pub --wait-reader waits for it
// (the publisher's own match count cannot show that this side has matched too).
// Optionally writes a JSON summary (the transport benchmark reads it).
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include <spdlog/spdlog.h>

#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "sensor_msgs/msg/Image.h"
#include "test_image.hpp"
#include "test_program.hpp"

using namespace kestrel::runtime;

namespace {

struct ImageSubscriber {
  ImageSubscriber(Node& node, int expected, double idle_timeout_s, std::string json_path)
      : node(node), expected(expected), json_path(std::move(json_path)),
        sub(node, kestrel::topics::depth_image,
            Subscriber<sensor_msgs::msg::Image>::Callback(
                [this](const sensor_msgs::msg::Image& img, const SampleMeta& meta) { on_image(img, meta); }),
            SubscriberOptions{Delivery::Loop, 100000}) {
    last_activity = now_s();
    start = last_activity;
    node.every(std::chrono::milliseconds(200), [this, idle_timeout_s] {
      this->node.health().set_counter("image_publishers_matched", static_cast<uint64_t>(sub.matched_publishers()));
      std::lock_guard<std::mutex> lock(mutex);
      if (static_cast<int>(received.size()) >= this->expected) return finish();
      if (now_s() - last_activity > idle_timeout_s) {
        spdlog::error("no frame for {} s", idle_timeout_s);
        finish();
      }
    });
  }

  void on_image(const sensor_msgs::msg::Image& img, const SampleMeta& meta) {
    // Fast DDS stamps the sample when it reaches this reader: transport latency only.
    double latency_ms = 1e-6 * static_cast<double>(meta.reception_stamp_ns - to_ns(img.header().stamp()));
    std::lock_guard<std::mutex> lock(mutex);
    last_activity = now_s();
    unsigned index = 0;
    unsigned long long fnv = 0;
    if (std::sscanf(img.header().frame_id().c_str(), "frame %u fnv %llu", &index, &fnv) != 2) {
      ++malformed;
      return;
    }
    if (!received.insert(index).second) ++duplicates;
    latencies.push_back(latency_ms);
    bool same = img.encoding() == "16UC1" && img.step() == img.width() * 2 &&
                kestrel::test::checksum(img.data()) == fnv &&
                img.data() == kestrel::test::make_depth_frame(index, img.width(), img.height());
    if (!same) ++mismatched;
  }

  // Called with the mutex held.
  void finish() {
    if (done) return;
    done = true;
    auto lat = kestrel::summarize(latencies);
    int lost = expected - static_cast<int>(received.size());
    spdlog::info("received {} of {} frames: lost {}, mismatched {}, duplicates {}, malformed {}; latency p50 {:.3f} ms "
                 "p99 {:.3f} ms max {:.3f} ms",
                 received.size(), expected, lost, mismatched, duplicates, malformed, lat.p50, lat.p99, lat.max);
    if (!json_path.empty()) {
      // Six significant digits (ns at these latencies); kestrel-bench-transport reads samples_ms.
      const auto fig = [](double v) { return kestrel::json::significant(v, 6); };
      kestrel::json::Json j;
      j["expected"] = expected;
      j["received"] = received.size();
      j["lost"] = lost;
      j["mismatched"] = mismatched;
      j["latency_ms"] = {{"p50", fig(lat.p50)}, {"p99", fig(lat.p99)}, {"max", fig(lat.max)}, {"mean", fig(lat.mean)}};
      kestrel::json::Json& samples = j["samples_ms"] = kestrel::json::Json::array();
      for (double v : latencies) samples.push_back(fig(v));
      std::ofstream(json_path) << kestrel::json::to_text(j, -1);
    }
    bool ok = lost == 0 && mismatched == 0 && malformed == 0;
    node.request_stop(ok ? 0 : 1);
  }

  Node& node;
  int expected;
  std::string json_path;
  std::mutex mutex;
  std::set<unsigned> received;
  std::vector<double> latencies;
  int mismatched = 0, duplicates = 0, malformed = 0;
  double last_activity = 0, start = 0;
  bool done = false;
  Subscriber<sensor_msgs::msg::Image> sub;
};

}  // namespace

int main(int argc, char** argv) {
  std::string frames = "300", idle_timeout = "15", json;
  return kestrel::test::run_program(
      argc, argv, "test-image-sub",
      "Receives and verifies synthetic depth frames",
      {{"--frames", "frames expected", &frames},
       {"--idle-timeout", "give up after this many seconds without a frame", &idle_timeout},
       {"--json", "write a JSON summary here", &json}},
      [&](Node& node) {
        return std::make_shared<ImageSubscriber>(node, std::stoi(frames), std::stod(idle_timeout), json);
      });
}
