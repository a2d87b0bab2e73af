// Publishes the node's Health on system/health at 1 Hz from its own thread, and watches
// system/health for another process using this node's instance name. Internal.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "kestrel/common/process_stats.hpp"
#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/node.hpp"

namespace kestrel::runtime {

// Reports of one component the health writer keeps for late joiners (health_publisher.cpp says why).
inline constexpr int kHealthWriterDepth = 5;

struct Node::HealthPublisher {
  explicit HealthPublisher(Node& node);
  ~HealthPublisher();
  void stop();  // publishes a final "stopping" sample and joins the thread

 private:
  void run();
  void publish_once(double period_s);

  Node& node_;
  std::shared_ptr<detail::Writer> writer_;
  std::shared_ptr<detail::Reader> watcher_;
  ProcessStats process_;
  std::string host_;
  double start_s_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace kestrel::runtime
