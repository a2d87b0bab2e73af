// The recording behind `kestrel record`, without DDS: messages arrive from any thread (DDS
// listeners) with their CDR bytes and times, wait in a queue, and one writer thread puts them into
// MCAP files — so a slow disk or a compressing chunk never delays a subscriber.
//
//   Recorder rec({"flight.mcap"});
//   int odom = rec.add_channel({"/uav1/vehicle/odometry", schema_for("nav_msgs/msg/Odometry"), meta, true});
//   rec.push(odom, std::move(cdr), receive_ns, source_ns);   // from a DDS thread
//   RecorderStats s = rec.stop();                            // drains, writes the summary
//
// Log time is the receive time; publish time is the header stamp for types whose first field is a
// std_msgs/Header (stamp_in_header), else the writer's source timestamp. A chunk is written when
// it reaches the writer's chunk size or when its first message is chunk_duration_s old, so a killed
// recorder loses at most that much. A full queue (max_queue_bytes) drops the message and counts it;
// a full disk stops the recording with the file finished (failure() says so).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/recording/mcap_writer.hpp"
#include "kestrel/recording/ros2_schema.hpp"

namespace kestrel::recording {

struct RecorderOptions {
  std::string path;  // "flight.mcap"; when splitting: flight_0.mcap, flight_1.mcap, ...
  McapWriterOptions writer;
  double chunk_duration_s = 1.0;
  uint64_t split_size_bytes = 0;  // start a new file past this size (0: never)
  double split_duration_s = 0.0;  // ... or past this span of log time (0: never)
  uint64_t max_queue_bytes = 512u << 20;
  int writer_nice = 10;  // the writer thread's nice value above the process's (0: the same)
};

struct RecorderChannel {
  std::string topic;  // as recorded: "/uav1/vehicle/odometry"
  SchemaText schema;
  std::map<std::string, std::string> metadata;
  bool stamp_in_header = false;
};

struct ChannelCounts {
  std::string topic;
  uint64_t received = 0;       // pushed
  uint64_t written = 0;        // in a chunk on disk
  uint64_t dropped_queue = 0;  // the queue was full
  uint64_t dropped_stopped = 0;  // arrived after a failure or stop(), or lost in the chunk a full disk refused
  uint64_t bytes = 0;          // payload bytes written
};

struct RecorderStats {
  std::vector<ChannelCounts> channels;
  std::vector<std::string> files;
  uint64_t file_bytes = 0;       // on disk, all files
  uint64_t max_queue_bytes = 0;  // the deepest the queue got
  std::string failure;           // "" unless the writer stopped (disk full, I/O error)
};

class Recorder {
 public:
  // Opens the first file; throws McapError (exists, cannot create).
  explicit Recorder(const RecorderOptions& options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Thread safe; returns the channel's index for push().
  int add_channel(const RecorderChannel& channel);
  // Thread safe; never waits for the disk. False if the message was dropped (counted).
  bool push(int channel, std::vector<uint8_t>&& cdr, int64_t receive_ns, int64_t source_ns);
  // Drains the queue and finishes the files; idempotent. Later pushes are dropped.
  RecorderStats stop();
  RecorderStats stats() const;
  bool failed() const;

 private:
  struct Item;
  void run();
  void open_file();
  void write_item(Item& item);
  void commit_chunk();
  void split_if_due(uint64_t log_time);

  RecorderOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> queue_;
  uint64_t queue_bytes_ = 0;
  bool stopping_ = false;
  RecorderStats stats_;
  // Writer thread only:
  std::unique_ptr<McapWriter> writer_;
  std::vector<std::shared_ptr<const RecorderChannel>> known_;
  std::map<int, uint16_t> file_channel_ids_;  // recorder channel -> channel id in the open file
  std::map<std::string, uint16_t> schema_ids_;  // schema name -> id in the open file
  std::vector<std::pair<uint64_t, uint64_t>> pending_;  // per channel: messages, bytes in the open chunk
  std::vector<uint32_t> sequences_;
  uint64_t finished_bytes_ = 0;  // of the files already closed
  int file_index_ = 0;
  uint64_t file_first_log_time_ = 0;
  bool chunk_open_ = false;
  std::chrono::steady_clock::time_point chunk_opened_;
  std::thread thread_;
};

}  // namespace kestrel::recording
