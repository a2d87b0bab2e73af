// A mutex with priority inheritance (PTHREAD_PRIO_INHERIT): when the SCHED_FIFO setpoint thread
// waits for the bridge's lock held by a normal-priority thread (the MAVLink receive thread, a
// DDS callback), the holder runs at the waiter's priority until it unlocks, so a busy machine
// cannot stall the setpoint stream behind a preempted lock holder. Lockable (std::lock_guard).
#pragma once

#include <pthread.h>

namespace kestrel::fc {

class PiMutex {
 public:
  PiMutex();
  ~PiMutex();
  PiMutex(const PiMutex&) = delete;
  PiMutex& operator=(const PiMutex&) = delete;
  void lock();
  void unlock();
  bool try_lock();

 private:
  pthread_mutex_t mutex_;
};

}  // namespace kestrel::fc
