// Every sample of a topic, as it arrives (on Fast DDS's thread, so a busy loop cannot delay or
// drop what is recorded), with its reception time; read from any thread. The recording the
// integration judges and the process benchmarks make of what a process publishes.
#pragma once

#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"

namespace kestrel::test {

template <class T>
class Recording {
 public:
  struct Sample {
    T message;
    int64_t received_ns;
  };
  // `keep` (optional) chooses the samples worth recording (e.g. one component's health).
  Recording(runtime::Node& node, const runtime::Topic<T>& topic, std::function<bool(const T&)> keep = {})
      : keep_(std::move(keep)),
        sub_(node, topic,
             typename runtime::Subscriber<T>::Callback([this](const T& m, const runtime::SampleMeta& meta) {
               if (keep_ && !keep_(m)) return;
               std::lock_guard<std::mutex> l(mutex_);
               samples_.push_back({m, meta.reception_stamp_ns > 0 ? meta.reception_stamp_ns : runtime::now_ns()});
             }),
             runtime::SubscriberOptions{runtime::Delivery::Immediate, 0}) {}

  std::vector<Sample> samples() const {
    std::lock_guard<std::mutex> l(mutex_);
    return samples_;
  }
  std::size_t size() const {
    std::lock_guard<std::mutex> l(mutex_);
    return samples_.size();
  }
  std::optional<T> latest() const {
    std::lock_guard<std::mutex> l(mutex_);
    if (samples_.empty()) return std::nullopt;
    return samples_.back().message;
  }

 private:
  std::function<bool(const T&)> keep_;
  mutable std::mutex mutex_;
  std::vector<Sample> samples_;
  runtime::Subscriber<T> sub_;
};

}  // namespace kestrel::test
