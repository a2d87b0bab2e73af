// Typed publishers and subscribers on registry topics.
//
//   Publisher<nav_msgs::msg::Odometry> odom(node, topics::odometry);
//   odom.publish(msg);
//   Subscriber<sensor_msgs::msg::Image> depth(node, topics::depth_image,
//       [&](const sensor_msgs::msg::Image& img) { ... });        // on the node's loop thread
//   Latest<nav_msgs::msg::Odometry> last_odom(node, topics::odometry);  // take-latest
//
// Subscriber callbacks run on the node's loop thread by default (Delivery::Loop): samples
// wait in a queue of queue_depth (default: the topic's QoS depth); when it is full the
// oldest is dropped and counted in health. Delivery::Immediate runs the callback on the
// Fast DDS thread instead (keep it short and thread safe).
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/node.hpp"

namespace kestrel::runtime {

template <class T>
class Publisher {
 public:
  Publisher(Node& node, const Topic<T>& topic) : writer_(detail::make_writer(node, topic.info)) {}
  bool publish(const T& sample) { return detail::write(*writer_, &sample); }
  int matched_subscribers() const { return detail::matched_readers(*writer_); }

 private:
  std::shared_ptr<detail::Writer> writer_;
};

enum class Delivery { Loop, Immediate };

struct SubscriberOptions {
  Delivery delivery = Delivery::Loop;
  int queue_depth = 0;  // 0: the topic's QoS depth (a keyed topic's: kKeyedQueueDepth)
};

// The loop queue of a keyed topic holds samples of every instance: its QoS depth (1 per
// instance) would let one component's sample push out another's that the loop had not yet
// taken. Seven components' 1 Hz health, phase-locked, then silenced one of them for seconds at a
// time while its other topics flowed (a mission aborted: "lost sim (silent on system/health for
// 3.0 s)").
inline constexpr int kKeyedQueueDepth = 64;

template <class T>
class Subscriber {
 public:
  using Callback = std::function<void(const T& sample, const SampleMeta& meta)>;

  Subscriber(Node& node, const Topic<T>& topic, std::function<void(const T&)> cb, SubscriberOptions opts = {})
      : Subscriber(node, topic, Callback([cb](const T& s, const SampleMeta&) { cb(s); }), opts) {}

  Subscriber(Node& node, const Topic<T>& topic, Callback cb, SubscriberOptions opts = {})
      : state_(std::make_shared<State>()) {
    state_->callback = std::move(cb);
    state_->node = &node;
    state_->depth = opts.queue_depth > 0    ? opts.queue_depth
                    : topic.info.qos.keyed ? std::max(kKeyedQueueDepth, topic.info.qos.depth)
                                           : std::max(1, topic.info.qos.depth);
    state_->counters = node.health().add_topic(topic.info.name, false);
    std::weak_ptr<State> weak = state_;
    Delivery delivery = opts.delivery;
    reader_ = detail::make_reader(node, topic.info, [weak, delivery](std::shared_ptr<void> sample, const SampleMeta& meta) {
      auto state = weak.lock();
      if (!state) return;
      auto typed = std::static_pointer_cast<T>(sample);
      if (delivery == Delivery::Immediate) {
        state->node->health().topic_event(*state->counters, false);
        state->callback(*typed, meta);
        return;
      }
      bool dropped = false;
      {
        std::lock_guard<std::mutex> lock(state->mutex);
        state->queue.emplace_back(std::move(typed), meta);
        if (static_cast<int>(state->queue.size()) > state->depth) {
          state->queue.pop_front();
          dropped = true;
        }
      }
      state->node->health().topic_event(*state->counters, dropped);
      state->node->post([weak] {
        auto s = weak.lock();
        if (!s) return;
        std::pair<std::shared_ptr<T>, SampleMeta> item;
        {
          std::lock_guard<std::mutex> lock(s->mutex);
          if (s->queue.empty()) return;  // dropped on overflow; its post finds nothing
          item = std::move(s->queue.front());
          s->queue.pop_front();
        }
        s->callback(*item.first, item.second);
      });
    });
  }

  int matched_publishers() const { return detail::matched_writers(*reader_); }

 private:
  struct State {
    std::mutex mutex;
    std::deque<std::pair<std::shared_ptr<T>, SampleMeta>> queue;
    Callback callback;
    Node* node = nullptr;
    int depth = 1;
    std::shared_ptr<TopicCounters> counters;
  };
  std::shared_ptr<State> state_;
  std::shared_ptr<detail::Reader> reader_;
};

// Keeps the newest sample of a topic; get() from any thread.
template <class T>
class Latest {
 public:
  Latest(Node& node, const Topic<T>& topic) : state_(std::make_shared<State>()) {
    state_->counters = node.health().add_topic(topic.info.name, false);
    std::weak_ptr<State> weak = state_;
    Node* n = &node;
    reader_ = detail::make_reader(node, topic.info, [weak, n](std::shared_ptr<void> sample, const SampleMeta& meta) {
      auto state = weak.lock();
      if (!state) return;
      std::lock_guard<std::mutex> lock(state->mutex);
      state->sample = std::static_pointer_cast<const T>(sample);
      state->received_ns = meta.reception_stamp_ns;
      n->health().topic_event(*state->counters, false);
    });
  }

  // The newest sample, or nullptr if none has arrived.
  std::shared_ptr<const T> get() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->sample;
  }
  // Seconds since the newest sample arrived; +inf if none has.
  double age_s() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    if (!state_->sample) return std::numeric_limits<double>::infinity();
    return 1e-9 * static_cast<double>(now_ns() - state_->received_ns);
  }

 private:
  struct State {
    mutable std::mutex mutex;
    std::shared_ptr<const T> sample;
    int64_t received_ns = 0;
    std::shared_ptr<TopicCounters> counters;
  };
  std::shared_ptr<State> state_;
  std::shared_ptr<detail::Reader> reader_;
};

}  // namespace kestrel::runtime
