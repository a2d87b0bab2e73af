#include "kestrel/recording/recorder.hpp"

#include <sys/resource.h>
#include <cerrno>
#include <sys/syscall.h>
#include <unistd.h>

#include <filesystem>

namespace kestrel::recording {

struct Recorder::Item {
  int channel = -1;
  std::shared_ptr<const RecorderChannel> definition;  // set: a channel to add to the file
  std::vector<uint8_t> cdr;
  int64_t receive_ns = 0;
  int64_t source_ns = 0;
};

namespace {

// The stamp of a std_msgs/Header that is the message's first field: right after the 4-byte
// encapsulation (int32 sec, uint32 nanosec need no padding there), in the payload's byte order.
uint64_t header_stamp_ns(const std::vector<uint8_t>& cdr, int64_t fallback_ns) {
  if (cdr.size() < 12) return static_cast<uint64_t>(fallback_ns);
  const bool little = (cdr[1] & 1) != 0;  // CDR_LE = 0x0001, PL_CDR_LE = 0x0003
  auto u32 = [&](std::size_t at) {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(cdr[at + (little ? i : 3 - i)]) << (8 * i);
    return v;
  };
  const int32_t sec = static_cast<int32_t>(u32(4));
  const uint32_t nanosec = u32(8);
  if (sec < 0 || nanosec >= 1000000000u) return static_cast<uint64_t>(fallback_ns);
  return static_cast<uint64_t>(sec) * 1000000000ull + nanosec;
}

bool splitting(const RecorderOptions& o) { return o.split_size_bytes > 0 || o.split_duration_s > 0.0; }

std::string split_name(const std::string& path, int index) {
  std::filesystem::path p(path);
  const std::string name = p.stem().string() + "_" + std::to_string(index) + p.extension().string();
  return (p.parent_path() / name).string();
}

}  // namespace

Recorder::Recorder(const RecorderOptions& options) : options_(options) {
  open_file();
  thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() { stop(); }

void Recorder::open_file() {
  const std::string path = splitting(options_) ? split_name(options_.path, file_index_) : options_.path;
  writer_ = std::make_unique<McapWriter>(path, options_.writer);
  file_channel_ids_.clear();
  file_first_log_time_ = 0;
  chunk_open_ = false;
  std::lock_guard<std::mutex> lock(mutex_);
  stats_.files.push_back(path);
}

int Recorder::add_channel(const RecorderChannel& channel) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int index = static_cast<int>(stats_.channels.size());
  ChannelCounts counts;
  counts.topic = channel.topic;
  stats_.channels.push_back(counts);
  Item item;
  item.channel = index;
  item.definition = std::make_shared<RecorderChannel>(channel);
  queue_.push_back(std::move(item));
  cv_.notify_one();
  return index;
}

bool Recorder::push(int channel, std::vector<uint8_t>&& cdr, int64_t receive_ns, int64_t source_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  ChannelCounts& c = stats_.channels.at(static_cast<std::size_t>(channel));
  ++c.received;
  if (stopping_ || !stats_.failure.empty()) {
    ++c.dropped_stopped;
    return false;
  }
  if (queue_bytes_ + cdr.size() > options_.max_queue_bytes) {
    ++c.dropped_queue;
    return false;
  }
  queue_bytes_ += cdr.size();
  stats_.max_queue_bytes = std::max(stats_.max_queue_bytes, queue_bytes_);
  Item item;
  item.channel = channel;
  item.cdr = std::move(cdr);
  item.receive_ns = receive_ns;
  item.source_ns = source_ns;
  queue_.push_back(std::move(item));
  cv_.notify_one();
  return true;
}

// Writer thread: the only user of writer_.
void Recorder::write_item(Item& item) {
  if (item.definition) {
    known_.resize(std::max(known_.size(), static_cast<std::size_t>(item.channel) + 1));
    known_[item.channel] = item.definition;
    pending_.resize(known_.size(), {0, 0});
    sequences_.resize(known_.size(), 0);
    return;
  }
  const RecorderChannel& def = *known_.at(static_cast<std::size_t>(item.channel));
  const uint64_t log_time = static_cast<uint64_t>(item.receive_ns);
  split_if_due(log_time);
  auto id = file_channel_ids_.find(item.channel);
  if (id == file_channel_ids_.end()) {
    // Channels join a file with their first message, so a topic nobody published is not in it.
    auto schema = schema_ids_.find(def.schema.name);
    if (schema == schema_ids_.end()) {
      schema = schema_ids_.emplace(def.schema.name, writer_->add_schema(def.schema.name, def.schema.encoding,
                                                                        def.schema.data)).first;
    }
    id = file_channel_ids_.emplace(item.channel, writer_->add_channel(schema->second, def.topic, "cdr", def.metadata))
             .first;
  }
  const uint64_t publish_time =
      def.stamp_in_header ? header_stamp_ns(item.cdr, item.source_ns) : static_cast<uint64_t>(item.source_ns);
  const std::size_t channel = static_cast<std::size_t>(item.channel);
  if (file_first_log_time_ == 0) file_first_log_time_ = log_time;
  if (!chunk_open_) {
    chunk_open_ = true;
    chunk_opened_ = std::chrono::steady_clock::now();
  }
  // Counted before the write: a chunk the disk refuses takes this message with it.
  auto& pending = pending_[channel];
  ++pending.first;
  pending.second += item.cdr.size();
  item.definition = nullptr;
  item.channel = -1 - item.channel;  // marks it as accounted for (see run())
  writer_->write(id->second, sequences_[channel]++, log_time, publish_time,
                 item.cdr.data(), item.cdr.size());
  if (writer_->open_chunk_messages() == 0) commit_chunk();  // the writer wrote a full chunk
}

// The messages of the chunk just written count as written.
void Recorder::commit_chunk() {
  chunk_open_ = false;
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    stats_.channels[i].written += pending_[i].first;
    stats_.channels[i].bytes += pending_[i].second;
    pending_[i] = {0, 0};
  }
  stats_.file_bytes = finished_bytes_ + writer_->bytes_on_disk();
}

void Recorder::split_if_due(uint64_t log_time) {
  if (!splitting(options_) || file_first_log_time_ == 0) return;
  const bool by_size = options_.split_size_bytes > 0 &&
                       writer_->bytes_on_disk() + writer_->open_chunk_bytes() >= options_.split_size_bytes;
  const bool by_time = options_.split_duration_s > 0.0 &&
                       static_cast<double>(log_time - std::min(log_time, file_first_log_time_)) * 1e-9 >=
                           options_.split_duration_s;
  if (!by_size && !by_time) return;
  writer_->close();
  commit_chunk();
  finished_bytes_ += writer_->bytes_on_disk();
  ++file_index_;
  open_file();
  schema_ids_.clear();
}

void Recorder::run() {
  // Below the DDS threads that feed the queue: under load they must keep up with discovery and
  // reception, the writer catches up when the CPU is free (the queue holds the difference).
  if (options_.writer_nice > 0) {
    errno = 0;
    const int base = ::getpriority(PRIO_PROCESS, 0);  // the process's nice value (-1 is a valid one)
    const int nice = std::min(19, (errno == 0 ? base : 0) + options_.writer_nice);
    if (::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), nice) != 0) {
      // Not allowed? Then the thread runs at the process's priority: slower under load, not wrong.
    }
  }
  const auto chunk_duration = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options_.chunk_duration_s));
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    auto ready = [&] { return !queue_.empty() || stopping_; };
    if (chunk_open_) {
      cv_.wait_until(lock, chunk_opened_ + chunk_duration, ready);
    } else {
      cv_.wait(lock, ready);
    }
    std::deque<Item> batch;
    batch.swap(queue_);
    queue_bytes_ = 0;
    const bool stop = stopping_;
    lock.unlock();
    std::string failure;
    try {
      for (auto& item : batch) write_item(item);  // a message is marked (channel < 0) once counted
      if (chunk_open_ && (stop || std::chrono::steady_clock::now() - chunk_opened_ >= chunk_duration)) {
        writer_->flush_chunk();
        commit_chunk();
      }
      if (stop) {
        writer_->close();
        commit_chunk();
      }
    } catch (const McapError& e) {  // a full disk (the file is finished) or an I/O error
      failure = e.what();
    }
    lock.lock();
    if (!failure.empty()) {
      stats_.failure = failure;
      for (std::size_t i = 0; i < pending_.size(); ++i) stats_.channels[i].dropped_stopped += pending_[i].first;
      // The messages of this batch that never reached the writer are lost as well.
      for (const auto& item : batch) {
        if (!item.definition && item.channel >= 0) ++stats_.channels[static_cast<std::size_t>(item.channel)].dropped_stopped;
      }
      queue_.clear();
      break;
    }
    if (stop) break;
  }
  stats_.file_bytes = finished_bytes_ + writer_->bytes_on_disk();
}

RecorderStats Recorder::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  return stats();
}

RecorderStats Recorder::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

bool Recorder::failed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !stats_.failure.empty();
}

}  // namespace kestrel::recording
