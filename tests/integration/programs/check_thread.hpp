// The thread an integration judge (or a process benchmark) runs its checks on, beside the node's
// loop: it runs `checks`, logs "<label>: PASSED" or "FAILED" (an exception is a failure, logged),
// and stops the node with exit code 0 or 1. Join it before the judge's members go.
#pragma once

#include <spdlog/spdlog.h>

#include <exception>
#include <functional>
#include <string>
#include <thread>

#include "kestrel/runtime/node.hpp"

namespace kestrel::test {

inline std::thread check_thread(runtime::Node& node, std::string label, std::function<bool()> checks) {
  return std::thread([&node, label = std::move(label), checks = std::move(checks)] {
    bool ok = false;
    try {
      ok = checks();
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
    }
    spdlog::info("{}: {}", label, ok ? "PASSED" : "FAILED");
    node.request_stop(ok ? 0 : 1);
  });
}

}  // namespace kestrel::test
