// kestrel-test-image-pub: publishes synthetic 16UC1 depth frames on camera/depth/image_rect_raw
// at a fixed rate once a subscriber has matched, each stamped with its send time and carrying
// "frame <i> fnv <checksum>" in frame_id. Used by the image-exchange integration test and the
// transport benchmark.
#include <chrono>
#include <thread>

#include <spdlog/spdlog.h>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "sensor_msgs/msg/Image.h"
#include "test_image.hpp"

using namespace kestrel::runtime;

namespace {

struct ImagePublisher {
  ImagePublisher(Node& node, int frames, double rate_hz, uint32_t width, uint32_t height, double match_timeout_s)
      : pub(node, kestrel::topics::depth_image) {
    thread = std::thread([=, &node] {
      auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(match_timeout_s);
      while (pub.matched_subscribers() == 0 && !node.stop_requested()) {
        if (std::chrono::steady_clock::now() > deadline) {
          spdlog::error("no subscriber matched within {} s", match_timeout_s);
          node.request_stop(1);
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      // Let the subscriber's side of the match settle too before the first frame.
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      sensor_msgs::msg::Image img;
      img.height(height);
      img.width(width);
      img.encoding("16UC1");
      img.is_bigendian(0);
      img.step(width * 2);
      auto period = std::chrono::duration<double>(1.0 / rate_hz);
      auto next = std::chrono::steady_clock::now();
      for (int i = 0; i < frames && !node.stop_requested(); ++i) {
        img.data(kestrel::test::make_depth_frame(static_cast<uint32_t>(i), width, height));
        img.header().frame_id("frame " + std::to_string(i) + " fnv " +
                              std::to_string(kestrel::test::checksum(img.data())));
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
        img.header().stamp(to_time_msg(now_ns()));
        if (!pub.publish(img)) spdlog::warn("frame {} was not accepted by DDS", i);
      }
      spdlog::info("published {} frames", frames);
      // Keep the writer alive a moment so the last frames are delivered before it goes.
      std::this_thread::sleep_for(std::chrono::milliseconds(1000));
      node.request_stop(0);
    });
  }
  ~ImagePublisher() {
    if (thread.joinable()) thread.join();
  }
  Publisher<sensor_msgs::msg::Image> pub;
  std::thread thread;
};

}  // namespace

int main(int argc, char** argv) {
  std::string frames = "300", rate = "30", width = "848", height = "480", match_timeout = "20";
  ComponentSpec spec{"test-image-pub", "Publishes synthetic depth frames for transport tests",
                     [&](Node& node, const kestrel::Config&) {
                       return std::make_shared<ImagePublisher>(node, std::stoi(frames), std::stod(rate),
                                                               std::stoul(width), std::stoul(height),
                                                               std::stod(match_timeout));
                     },
                     false,
                     {{"--frames", "frames to send", &frames},
                      {"--rate-hz", "frames per second", &rate},
                      {"--width", "image width", &width},
                      {"--height", "image height", &height},
                      {"--match-timeout", "seconds to wait for a subscriber", &match_timeout}},
      "kestrel-test-image-pub"};
  return run_component(argc, argv, spec);
}
