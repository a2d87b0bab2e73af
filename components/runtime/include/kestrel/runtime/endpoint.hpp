// Type-erased DDS writers and readers; pubsub.hpp puts types on them. Internal to the
// runtime and its templates: components use Publisher / Subscriber.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/runtime/topics.hpp"

namespace kestrel::runtime {

class Node;

struct SampleMeta {
  int64_t source_stamp_ns = 0;     // when the writer wrote it (writer's clock)
  int64_t reception_stamp_ns = 0;  // when it arrived here
  uint32_t serialized_bytes = 0;   // CDR size, only when the reader asked for it
};

namespace detail {

class Writer;
class Reader;

std::shared_ptr<Writer> make_writer(Node& node, const TopicInfo& topic);
// Returns false (and counts a drop) if DDS refused the sample.
bool write(Writer& writer, const void* sample);
int matched_readers(const Writer& writer);
// Reliable writers: waits until every matched reader acknowledged every sample (false on timeout).
bool wait_for_acknowledgments(Writer& writer, double timeout_s);

// The sample is a heap object of the topic's type owned by the shared_ptr.
using SampleCallback = std::function<void(std::shared_ptr<void> sample, const SampleMeta& meta)>;
struct ReaderOptions {
  bool measure_size = false;  // fill SampleMeta::serialized_bytes (costs a size pass)
};
// on_sample runs on a Fast DDS thread.
std::shared_ptr<Reader> make_reader(Node& node, const TopicInfo& topic, SampleCallback on_sample,
                                    ReaderOptions options = {});
int matched_writers(const Reader& reader);

// CDR bytes (with the 4-byte encapsulation header) of a sample of the topic's type.
std::vector<uint8_t> serialize(const TopicInfo& topic, const void* sample);
// The name the generated type support registers for a type (what goes on the wire).
std::string generated_type_name(const std::string& dds_type_name);
// The inverse of serialize; returns nullptr if the bytes do not decode.
std::shared_ptr<void> deserialize(const TopicInfo& topic, const std::vector<uint8_t>& cdr);

}  // namespace detail
}  // namespace kestrel::runtime
