#include "kestrel/runtime/health.hpp"

#include <spdlog/spdlog.h>

namespace kestrel::runtime {

const char* to_string(HealthState s) {
  switch (s) {
    case HealthState::Starting: return "starting";
    case HealthState::Running: return "running";
    case HealthState::Degraded: return "degraded";
    case HealthState::Error: return "error";
    case HealthState::Stopping: return "stopping";
  }
  return "unknown";
}

Health::Health() = default;

void Health::set_state(HealthState state) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_ = state;
}

HealthState Health::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

void Health::report_error(const std::string& message) {
  bool changed = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    changed = message != last_error_;
    last_error_ = message;
    if (state_ == HealthState::Running) state_ = HealthState::Degraded;
  }
  if (changed) spdlog::warn("{}", message);
}

void Health::clear_error() {
  std::lock_guard<std::mutex> lock(mutex_);
  last_error_.clear();
  if (state_ == HealthState::Degraded) state_ = HealthState::Running;
}

bool Health::data_error(const std::string& counter, const std::string& message, double now_s,
                        double report_period_s) {
  bool report = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!counter.empty()) ++counters_[counter];
    ++counters_["errors"];
    last_data_error_s_ = now_s;
    if (now_s - last_data_report_s_ >= report_period_s) {
      last_data_report_s_ = now_s;
      report = true;
    }
  }
  if (report) report_error(message);
  return report;
}

void Health::clear_data_error_if_quiet(double now_s, double clear_after_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (state_ != HealthState::Degraded || now_s - last_data_error_s_ <= clear_after_s) return;
  last_error_.clear();
  state_ = HealthState::Running;
}

void Health::count(const std::string& name, uint64_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  counters_[name] += n;
}

void Health::set_counter(const std::string& name, uint64_t value) {
  std::lock_guard<std::mutex> lock(mutex_);
  counters_[name] = value;
}

uint64_t Health::counter(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = counters_.find(name);
  return it == counters_.end() ? 0 : it->second;
}

void Health::record_ms(const std::string& name, double ms) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& v = timings_[name];
  if (v.size() < 100000) v.push_back(ms);  // bounded even if nobody reports
}

void Health::record_loop_ms(double ms) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (loop_ms_.size() < 100000) loop_ms_.push_back(ms);
}

std::shared_ptr<TopicCounters> Health::add_topic(const std::string& topic, bool publish) {
  auto t = std::make_shared<TopicCounters>();
  t->topic = topic;
  t->publish = publish;
  std::lock_guard<std::mutex> lock(mutex_);
  topics_.push_back(t);
  return t;
}

void Health::topic_event(TopicCounters& t, bool dropped) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (dropped) {
    ++t.dropped;
  } else {
    ++t.count;
  }
}

Health::Report Health::take_report(double period_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  Report r;
  r.state = state_;
  r.last_error = last_error_;
  r.loop_ms = summarize(loop_ms_);
  loop_ms_.clear();
  for (const auto& t : topics_) {
    uint64_t& before = count_at_last_report_[t.get()];
    double rate = period_s > 0 ? static_cast<double>(t->count - before) / period_s : 0.0;
    before = t->count;
    r.topics.push_back({t->topic, t->publish, rate, t->count, t->dropped});
  }
  for (const auto& kv : counters_) r.counters.emplace_back(kv.first, kv.second);
  for (auto& kv : timings_) {
    r.timings.push_back({kv.first, summarize(kv.second)});
    kv.second.clear();
  }
  return r;
}

}  // namespace kestrel::runtime
