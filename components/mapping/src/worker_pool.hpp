// A fixed set of threads that run the parts of one job and then wait (private). The local map
// uses it to mark one scan's rays in parallel: marking is a set union, so the result does not
// depend on how the rays are split or in which order the parts run.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace kestrel::mapping {

class WorkerPool {
 public:
  explicit WorkerPool(int parts);  // parts - 1 threads; the caller of run() does part 0
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int parts() const { return parts_; }
  // Runs work(0) .. work(parts - 1) and returns when all are done. Not reentrant.
  void run(const std::function<void(int)>& work);

 private:
  void loop(int part);
  int parts_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* work_ = nullptr;
  unsigned long generation_ = 0;
  int running_ = 0;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace kestrel::mapping
