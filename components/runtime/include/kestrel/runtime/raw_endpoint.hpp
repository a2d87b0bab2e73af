// Untyped endpoints on registry topics: samples as their CDR bytes (the 4-byte encapsulation
// included), exactly as they travel, for the tools that record and replay any topic
// (`kestrel record`, `kestrel play`). The type on the wire is the topic's registered one (same DDS
// type name, same key), so raw endpoints match typed ones; nothing is deserialised on the way in.
//
// A participant carries a type either typed or raw: a node that records or replays a topic's type
// must not also publish or subscribe to it typed (std::runtime_error says so).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/qos.hpp"
#include "kestrel/runtime/topics.hpp"

namespace kestrel::runtime {

class Node;
class RawReader;
class RawWriter;

// Runs on a Fast DDS thread; the bytes are the callback's to keep.
using RawCallback = std::function<void(std::vector<uint8_t>&& cdr, const SampleMeta& meta)>;

struct RawReaderOptions {
  int depth = 0;  // KEEP_LAST depth of the reader (0: the topic's)
};

std::shared_ptr<RawReader> make_raw_reader(Node& node, const TopicInfo& topic, RawCallback on_sample,
                                           RawReaderOptions options = {});
int matched_writers(const RawReader& reader);

// qos: the writer's (a recording's, which may differ from the registry's; keyed comes from the topic).
std::shared_ptr<RawWriter> make_raw_writer(Node& node, const TopicInfo& topic, const Qos& qos);
// False if DDS refused the sample.
bool write_raw(RawWriter& writer, const uint8_t* cdr, std::size_t size);
int matched_readers(const RawWriter& writer);
// Reliable writers: waits until every matched reader acknowledged every sample (false on timeout).
bool wait_for_acknowledgments(RawWriter& writer, double timeout_s);

// True if the bytes decode as the topic's type with the generated deserialiser (what a subscriber
// would do with them). Thread safe.
bool decodes(const TopicInfo& topic, const uint8_t* cdr, std::size_t size);

}  // namespace kestrel::runtime
