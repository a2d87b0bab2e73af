#include "health_publisher.hpp"

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "kestrel/runtime/convert.hpp"
#include "kestrel_msgs/msg/Health.h"

namespace kestrel::runtime {

namespace {
std::string this_host() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}
// Uptimes are process time (system clock), also when the node follows a replay's clock.
double uptime_clock_s() { return 1e-9 * static_cast<double>(system_now_ns()); }
}  // namespace

Node::HealthPublisher::HealthPublisher(Node& node) : node_(node), host_(this_host()), start_s_(uptime_clock_s()) {
  // The writer keeps a few reports per component (readers keep the newest, as the registry says):
  // a late joiner that takes more (a recorder) still gets the first one when it learned of this
  // writer up to a few seconds late - seen with shared memory, the recorder's reader matching a
  // process's writers ~1 s after they were made, when the second report had replaced the first.
  TopicInfo health = topics::health.info;
  health.qos.depth = kHealthWriterDepth;
  writer_ = detail::make_writer(node, health);
  if (node.options().exclusive) {
    // Another host may run a process under this name: its health names it.
    const std::string me = node.instance();
    const std::string host = host_;
    const uint32_t pid = static_cast<uint32_t>(getpid());
    const double start_s = start_s_;
    Node* n = &node;
    watcher_ = detail::make_reader(node, topics::health.info, [=](std::shared_ptr<void> s, const SampleMeta&) {
      auto* h = static_cast<kestrel_msgs::msg::Health*>(s.get());
      if (h->component_name() != me || (h->host() == host && h->pid() == pid)) return;
      if (h->state() == kestrel_msgs::msg::Health_Constants::STATE_STOPPING) return;
      // Both see each other; the one that started later yields (uptimes, not clocks, are
      // compared, so hosts need not agree on the time).
      const double my_uptime = uptime_clock_s() - start_s;
      if (h->uptime_s() < my_uptime ||
          (h->uptime_s() == my_uptime && std::make_pair(h->host(), h->pid()) < std::make_pair(host, pid))) {
        return;
      }
      spdlog::error("another '{}' is running on {} (pid {}) for this vehicle and domain; stopping", me, h->host(),
                    h->pid());
      n->request_stop(3);
    });
  }
  thread_ = std::thread([this] { run(); });
}

Node::HealthPublisher::~HealthPublisher() { stop(); }

void Node::HealthPublisher::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  node_.health().set_state(HealthState::Stopping);
  publish_once(1.0);
  // The participant goes right after this: let every reader acknowledge the last report first. In a
  // loaded run a recorder missed the simulator's and perception's: they deleted their writers before
  // the report had reached it. At most a second when a reader does not answer.
  detail::wait_for_acknowledgments(*writer_, 1.0);
  watcher_.reset();
}

void Node::HealthPublisher::run() {
  auto last = std::chrono::steady_clock::now();
  publish_once(1.0);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    cv_.wait_for(lock, std::chrono::seconds(1));
    if (stopping_) break;
    lock.unlock();
    auto now = std::chrono::steady_clock::now();
    publish_once(std::chrono::duration<double>(now - last).count());
    last = now;
    lock.lock();
  }
}

void Node::HealthPublisher::publish_once(double period_s) {
  auto report = node_.health().take_report(period_s);
  kestrel_msgs::msg::Health msg;
  msg.header().stamp(to_time_msg(now_ns()));
  msg.header().frame_id("");
  msg.component_name(node_.instance());
  msg.host(host_);
  msg.pid(static_cast<uint32_t>(getpid()));
  msg.state(static_cast<uint8_t>(report.state));
  msg.uptime_s(uptime_clock_s() - start_s_);
  msg.loop_latency_p50_ms(report.loop_ms.p50);
  msg.loop_latency_p99_ms(report.loop_ms.p99);
  msg.cpu_percent(static_cast<float>(process_.cpu_percent()));
  msg.rss_mb(static_cast<float>(ProcessStats::rss_mb()));
  for (const auto& t : report.topics) {
    kestrel_msgs::msg::TopicStat ts;
    ts.topic(t.topic);
    ts.direction(t.publish ? kestrel_msgs::msg::TopicStat_Constants::PUBLISH
                           : kestrel_msgs::msg::TopicStat_Constants::SUBSCRIBE);
    ts.rate_hz(t.rate_hz);
    ts.count(t.count);
    ts.dropped(t.dropped);
    msg.topics().push_back(ts);
  }
  for (const auto& c : report.counters) {
    kestrel_msgs::msg::Counter counter;
    counter.name(c.first);
    counter.value(c.second);
    msg.counters().push_back(counter);
  }
  for (const auto& t : report.timings) {
    kestrel_msgs::msg::Timing timing;
    timing.name(t.name);
    timing.p50_ms(t.ms.p50);
    timing.p99_ms(t.ms.p99);
    timing.max_ms(t.ms.max);
    timing.samples(static_cast<uint32_t>(t.ms.count));
    msg.timings().push_back(timing);
  }
  msg.last_error(report.last_error);
  detail::write(*writer_, &msg);
}

}  // namespace kestrel::runtime
