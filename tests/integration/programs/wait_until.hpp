// How the integration test programs wait: until a condition holds, polled every 10 ms, with a
// timeout that only bounds a broken run. The timeout's expiry is a failure that names what did
// not arrive; a fixed sleep followed by a check is never a wait (it passes or fails with the
// machine's load, and a check after it may pass on nothing having arrived at all).
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "kestrel/runtime/node.hpp"

namespace kestrel::test {

// True as soon as `condition` holds; false (logged as an error naming `what`) if it still does
// not after timeout_s, or if the node is asked to stop first.
inline bool wait_until(const runtime::Node& node, const std::function<bool()>& condition, double timeout_s,
                       const std::string& what) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!node.stop_requested() && std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (condition()) return true;
  if (node.stop_requested()) {
    spdlog::error("stopped while waiting for {}", what);
  } else {
    spdlog::error("timed out after {} s waiting for {}", timeout_s, what);
  }
  return false;
}

}  // namespace kestrel::test
