#include "kestrel/runtime/node.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include <spdlog/spdlog.h>

#include "health_publisher.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/endpoint.hpp"
#include "participant.hpp"
#include "rosgraph_msgs/msg/Clock.h"

namespace kestrel::runtime {

namespace {
// The recorded clock (NodeOptions::recorded_clock): one per process, as the time is.
std::atomic<bool> g_recorded_clock{false};
std::atomic<int64_t> g_recorded_clock_ns{0};
}  // namespace

int64_t system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

int64_t now_ns() { return g_recorded_clock.load() ? g_recorded_clock_ns.load() : system_now_ns(); }

bool profile_has_local_participant(const NodeOptions& options) {
  return detail::Participant::profile_exists(options, "kestrel_local");
}

double parse_wait_for_recorder(const std::string& value) {
  if (value.empty() || value == "false" || value == "0") return 0.0;
  if (value == "true") return 10.0;
  try {
    std::size_t used = 0;
    const double s = std::stod(value, &used);
    if (used == value.size() && s >= 0.0 && s <= 600.0) return s;
  } catch (const std::exception&) {
  }
  throw StartupError("KESTREL_WAIT_FOR_RECORDER='" + value + "': expected true, false or seconds in [0, 600]");
}
double now_s() { return 1e-9 * static_cast<double>(now_ns()); }

struct Node::Loop {
  using Clock = std::chrono::steady_clock;
  struct Timer {
    std::chrono::nanoseconds period;
    Clock::time_point next;
    std::function<void()> fn;
  };
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::function<void()>> tasks;
  std::vector<Timer> timers;
  bool stop = false;
  int exit_code = 0;
};

namespace {

// One instance per name on this host: an advisory lock that dies with the process.
int take_instance_lock(const NodeOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "kestrel-locks";
  std::error_code ec;
  fs::create_directories(dir, ec);
  ::chmod(dir.c_str(), 01777);
  const fs::path file = dir / ("domain" + std::to_string(o.domain_id) + "-" + o.vehicle + "-" + o.instance + ".lock");
  int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) throw StartupError("cannot open the instance lock " + file.string());
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    std::string other;
    std::ifstream in(file);
    std::getline(in, other);
    ::close(fd);
    throw StartupError("another '" + o.instance + "' is already running on this host (vehicle " + o.vehicle +
                       ", domain " + std::to_string(o.domain_id) + (other.empty() ? "" : ", pid " + other) +
                       "); stop it or start this one with --name");
  }
  std::string pid = std::to_string(getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) {
    ssize_t n = ::write(fd, pid.data(), pid.size());
    (void)n;
  }
  return fd;
}

}  // namespace

Node::Node(NodeOptions options) : options_(std::move(options)), health_(std::make_unique<Health>()),
                                  loop_(std::make_unique<Loop>()) {
  if (options_.instance.empty()) options_.instance = options_.component;
  if (options_.exclusive) lock_fd_ = take_instance_lock(options_);
  try {
    participant_ = std::make_unique<detail::Participant>(options_, "kestrel");
    // A CLI watching discovery must see host-local topics too.
    if (options_.track_discovery) participant_for(TopicInfo{"", "", "", {}, true});
    if (options_.recorded_clock) {
      g_recorded_clock = true;
      clock_reader_ = detail::make_reader(*this, topics::clock.info, [](std::shared_ptr<void> s, const SampleMeta&) {
        g_recorded_clock_ns = to_ns(static_cast<rosgraph_msgs::msg::Clock*>(s.get())->clock());
      });
    }
    if (options_.publish_health) health_publisher_ = std::make_unique<HealthPublisher>(*this);
  } catch (...) {
    clock_reader_.reset();
    health_publisher_.reset();
    participant_.reset();
    if (lock_fd_ >= 0) ::close(lock_fd_);
    throw;
  }
}

Node::~Node() {
  // Stop publishing health (with a last "stopping" sample) before the participant goes.
  if (health_publisher_) health_publisher_->stop();
  health_publisher_.reset();
  clock_reader_.reset();
  if (options_.recorded_clock) g_recorded_clock = false;
  local_participant_.reset();
  participant_.reset();
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

detail::Participant& Node::participant_for(const TopicInfo& topic) {
  if (!topic.host_local) return *participant_;
  std::lock_guard<std::mutex> lock(local_mutex_);
  if (local_profile_ < 0) local_profile_ = detail::Participant::profile_exists(options_, "kestrel_local") ? 1 : 0;
  if (local_profile_ == 0) return *participant_;
  if (!local_participant_) local_participant_ = std::make_unique<detail::Participant>(options_, "kestrel_local");
  return *local_participant_;
}

std::vector<detail::Participant*> Node::participants() {
  std::vector<detail::Participant*> out{participant_.get()};
  std::lock_guard<std::mutex> lock(local_mutex_);
  if (local_participant_) out.push_back(local_participant_.get());
  return out;
}

void Node::post(std::function<void()> fn) {
  {
    std::lock_guard<std::mutex> lock(loop_->mutex);
    loop_->tasks.push_back(std::move(fn));
  }
  loop_->cv.notify_one();
}

void Node::every(std::chrono::nanoseconds period, std::function<void()> fn) {
  if (period.count() <= 0) throw std::invalid_argument("timer period must be positive");
  {
    std::lock_guard<std::mutex> lock(loop_->mutex);
    loop_->timers.push_back({period, Loop::Clock::now() + period, std::move(fn)});
  }
  loop_->cv.notify_one();
}

void Node::request_stop(int exit_code) {
  {
    std::lock_guard<std::mutex> lock(loop_->mutex);
    if (!loop_->stop) loop_->exit_code = exit_code;
    loop_->stop = true;
  }
  loop_->cv.notify_all();
}

bool Node::stop_requested() const {
  std::lock_guard<std::mutex> lock(loop_->mutex);
  return loop_->stop;
}

int Node::spin() {
  if (health_->state() == HealthState::Starting) health_->set_state(HealthState::Running);
  auto& L = *loop_;
  std::unique_lock<std::mutex> lock(L.mutex);
  while (!L.stop) {
    std::function<void()> work;
    if (!L.tasks.empty()) {
      work = std::move(L.tasks.front());
      L.tasks.pop_front();
    } else {
      auto now = Loop::Clock::now();
      auto due = std::min_element(L.timers.begin(), L.timers.end(),
                                  [](const Loop::Timer& a, const Loop::Timer& b) { return a.next < b.next; });
      if (due != L.timers.end() && due->next <= now) {
        work = due->fn;
        due->next += due->period;
        if (due->next <= now) due->next = now + due->period;  // fell behind: skip, don't burst
      } else if (due != L.timers.end()) {
        L.cv.wait_until(lock, due->next);
        continue;
      } else {
        L.cv.wait(lock);
        continue;
      }
    }
    lock.unlock();
    auto t0 = Loop::Clock::now();
    try {
      work();
    } catch (const std::exception& e) {
      health_->report_error(std::string("loop callback threw: ") + e.what());
    }
    health_->record_loop_ms(std::chrono::duration<double, std::milli>(Loop::Clock::now() - t0).count());
    lock.lock();
  }
  health_->set_state(HealthState::Stopping);
  return L.exit_code;
}

}  // namespace kestrel::runtime
