// Small pieces of a live stream's fault handling, apart from the device so they can be tested:
// the reconnect back-off and the frame-counter gap count (dropped frames).
#pragma once

#include <cstdint>
#include <optional>

namespace kestrel::capture {

// Delays between reconnect attempts: initial, 2x, 4x, ... up to max; reset() after a success.
class Backoff {
 public:
  Backoff(double initial_s, double max_s);  // 0 < initial_s <= max_s, else std::invalid_argument
  double next_s();                          // the delay before the next attempt
  void reset() { attempts_ = 0; }
  int attempts() const { return attempts_; }

 private:
  double initial_s_, max_s_;
  int attempts_ = 0;
};

// Frames the device numbered but never delivered: a jump of the per-stream frame counter from
// n to n + k + 1 means k frames lost (USB bandwidth, a busy host). A counter that goes back
// (restart after a reconnect) starts a new count without loss.
class FrameGapCounter {
 public:
  // Returns the frames lost just before this one.
  uint64_t observe(uint64_t frame_number);
  uint64_t lost() const { return lost_; }
  void restart() { last_.reset(); }

 private:
  std::optional<uint64_t> last_;
  uint64_t lost_ = 0;
};

}  // namespace kestrel::capture
