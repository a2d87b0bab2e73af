// Runs the GlobalMap (OctoMap) on its own worker thread (map server issue, items 1 and 4), so
// OctoMap never delays the local grid: submit() only queues, and saving, snapshots for
// map/octomap and clearing run on the worker between scans, so fusion never stops (scans queue
// meanwhile). Work runs in submission order, so a frame's Re-Free follows its scan.
//
// The queue holds at most max_queued_scans scans; when the worker falls behind, the oldest
// queued scan is dropped and counted (the local grid has it already). Other jobs are never
// dropped. All methods are thread safe. The destructor finishes every queued job, then joins.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "kestrel/common/stats.hpp"
#include "kestrel/mapping/global_map.hpp"

namespace kestrel::mapping {

struct AsyncGlobalMapStats {
  std::uint64_t scans_integrated = 0;
  std::uint64_t scans_refused = 0;
  std::uint64_t scans_dropped = 0;  // queue full: the oldest waiting scan was dropped
  std::uint64_t refree_lists = 0;
  std::uint64_t job_errors = 0;     // exceptions thrown by a job (logged by the caller's future)
  std::size_t queued = 0;
  Percentiles integrate_ms;  // per scan, recent window
};

class AsyncGlobalMap {
 public:
  AsyncGlobalMap(GlobalMap map, std::size_t max_queued_scans, RefreeConfig refree);
  ~AsyncGlobalMap();
  AsyncGlobalMap(const AsyncGlobalMap&) = delete;
  AsyncGlobalMap& operator=(const AsyncGlobalMap&) = delete;

  void submit(std::shared_ptr<const Scan> scan);
  void submit(std::shared_ptr<const ObstacleList> obstacles);
  std::future<OctomapSnapshot> snapshot();
  std::future<IoResult> save_bt(const std::string& path);
  std::future<void> clear();
  // Runs fn(map) on the worker, after everything submitted before (tests, queries, loading).
  template <class F>
  auto run(F fn) -> std::future<decltype(fn(std::declval<GlobalMap&>()))> {
    using R = decltype(fn(std::declval<GlobalMap&>()));
    auto task = std::make_shared<std::packaged_task<R(GlobalMap&)>>(std::move(fn));
    std::future<R> result = task->get_future();
    push(false, [task](GlobalMap& m) { (*task)(m); });
    return result;
  }
  // Called on the worker after each scan with its result and integration time (ms), e.g. for
  // health timings. Set it before the first submit(); it must be thread safe.
  void set_scan_observer(std::function<void(const ScanResult&, double ms)> observer);
  // Blocks until every job submitted before this call has run.
  void flush();
  AsyncGlobalMapStats stats() const;

 private:
  struct Job {
    bool is_scan;
    std::function<void(GlobalMap&)> fn;
  };
  void push(bool is_scan, std::function<void(GlobalMap&)> fn);
  void worker();

  GlobalMap map_;
  std::function<void(const ScanResult&, double)> scan_observer_;  // guarded by mutex_ (set before use)
  const std::size_t max_queued_scans_;
  const RefreeConfig refree_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> queue_;
  std::size_t queued_scans_ = 0;
  bool stopping_ = false;
  std::atomic<std::uint64_t> scans_integrated_{0}, scans_refused_{0}, scans_dropped_{0}, refree_lists_{0},
      job_errors_{0};
  mutable std::mutex timing_mutex_;
  SampleWindow integrate_ms_{1024};
  std::thread thread_;  // last: starts after everything above is constructed
};

}  // namespace kestrel::mapping
