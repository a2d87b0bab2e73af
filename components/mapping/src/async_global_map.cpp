#include "kestrel/common/clock.hpp"
#include "kestrel/mapping/async_global_map.hpp"

#include <chrono>
#include <stdexcept>

namespace kestrel::mapping {

AsyncGlobalMap::AsyncGlobalMap(GlobalMap map, std::size_t max_queued_scans, RefreeConfig refree)
    : map_(std::move(map)), max_queued_scans_(max_queued_scans), refree_(refree) {
  if (max_queued_scans == 0) throw std::invalid_argument("global map: max_queued_scans must be at least 1");
  refree_.validate();
  thread_ = std::thread([this] { worker(); });
}

AsyncGlobalMap::~AsyncGlobalMap() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void AsyncGlobalMap::push(bool is_scan, std::function<void(GlobalMap&)> fn) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (is_scan && queued_scans_ >= max_queued_scans_) {
      for (auto it = queue_.begin(); it != queue_.end(); ++it) {
        if (it->is_scan) {
          queue_.erase(it);
          --queued_scans_;
          ++scans_dropped_;
          break;
        }
      }
    }
    queue_.push_back({is_scan, std::move(fn)});
    if (is_scan) ++queued_scans_;
  }
  wake_.notify_one();
}

void AsyncGlobalMap::submit(std::shared_ptr<const Scan> scan) {
  if (!scan) return;
  push(true, [this, scan = std::move(scan)](GlobalMap& m) {
    const auto t0 = SteadyClock::now();
    const ScanResult r = m.integrate(*scan);
    const double ms = ms_since(t0);
    (r.accepted ? scans_integrated_ : scans_refused_)++;
    {
      std::lock_guard<std::mutex> lock(timing_mutex_);
      integrate_ms_.add(ms);
    }
    std::function<void(const ScanResult&, double)> observer;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      observer = scan_observer_;
    }
    if (observer) observer(r, ms);
  });
}

void AsyncGlobalMap::submit(std::shared_ptr<const ObstacleList> obstacles) {
  if (!obstacles) return;
  push(false, [this, obstacles = std::move(obstacles)](GlobalMap& m) {
    m.refree(*obstacles, refree_);
    ++refree_lists_;
  });
}

std::future<OctomapSnapshot> AsyncGlobalMap::snapshot() {
  return run([](GlobalMap& m) { return m.snapshot(); });
}

std::future<IoResult> AsyncGlobalMap::save_bt(const std::string& path) {
  return run([path](GlobalMap& m) { return m.save_bt(path); });
}

std::future<void> AsyncGlobalMap::clear() {
  return run([](GlobalMap& m) { m.clear(); });
}

void AsyncGlobalMap::set_scan_observer(std::function<void(const ScanResult&, double ms)> observer) {
  std::lock_guard<std::mutex> lock(mutex_);
  scan_observer_ = std::move(observer);
}

void AsyncGlobalMap::flush() { run([](GlobalMap&) {}).wait(); }

AsyncGlobalMapStats AsyncGlobalMap::stats() const {
  AsyncGlobalMapStats s;
  s.scans_integrated = scans_integrated_;
  s.scans_refused = scans_refused_;
  s.scans_dropped = scans_dropped_;
  s.refree_lists = refree_lists_;
  s.job_errors = job_errors_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s.queued = queue_.size();
  }
  std::lock_guard<std::mutex> lock(timing_mutex_);
  s.integrate_ms = integrate_ms_.summarize();
  return s;
}

void AsyncGlobalMap::worker() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and everything queued has run
      job = std::move(queue_.front());
      queue_.pop_front();
      if (job.is_scan) --queued_scans_;
    }
    try {
      job.fn(map_);
    } catch (...) {
      // packaged_task jobs carry their exception to the caller's future; this catches the rest
      // (e.g. std::bad_alloc while integrating a scan) so that one bad job never ends fusion.
      ++job_errors_;
    }
  }
}

}  // namespace kestrel::mapping
