// What the runtime's DDS tests share: node options on a test's own domain and vehicle (tests in
// one process, or ctest -j, never see each other), and a wait on a condition.
#pragma once

#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "kestrel/runtime/node.hpp"

namespace kestrel::runtime::test {

// A CLI-like node (no health, no instance lock) unless told otherwise.
inline NodeOptions node_options(const std::string& name, int domain, const std::string& vehicle_prefix) {
  NodeOptions o;
  o.component = name;
  o.domain_id = domain;
  o.vehicle = vehicle_prefix + std::to_string(getpid());
  o.config_dir = KESTREL_SOURCE_DIR "/config";
  o.publish_health = false;
  o.exclusive = false;
  return o;
}

// True once p() is, false after `seconds`.
template <class Pred>
bool wait_for(Pred p, double seconds = 10.0) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (p()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace kestrel::runtime::test
