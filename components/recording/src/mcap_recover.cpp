#include "kestrel/recording/mcap_recover.hpp"

#include "kestrel/recording/mcap_reader.hpp"

namespace kestrel::recording {

RecoverResult recover(const std::string& in, const std::string& out, const McapWriterOptions& options) {
  McapReader reader(in);
  RecoverResult result;
  if (!reader.damage().empty()) {
    result.damage = "offset " + std::to_string(reader.damage_offset()) + ": " + reader.damage();
  }
  result.problems = reader.scan_problems();
  McapWriterOptions o = options;
  o.profile = reader.header().profile;
  McapWriter writer(out, o);
  std::map<uint16_t, uint16_t> schema_ids, channel_ids;  // old id -> new id
  for (const auto& [id, s] : reader.schemas()) schema_ids[id] = writer.add_schema(s.name, s.encoding, s.data);
  for (const auto& [id, c] : reader.channels()) {
    const auto schema = schema_ids.find(c.schema_id);
    channel_ids[id] = writer.add_channel(schema == schema_ids.end() ? 0 : schema->second, c.topic, c.message_encoding,
                                         c.metadata);
  }
  // Chunk by chunk, so one that cannot be read costs only its own messages.
  for (const auto& chunk : reader.chunk_indexes()) {
    try {
      reader.read_chunk_messages(chunk, {}, [&](const McapMessageView& m) {
        const auto id = channel_ids.find(m.channel_id);
        if (id == channel_ids.end()) return true;  // a channel without its Channel record: undecodable
        writer.write(id->second, m.sequence, m.log_time, m.publish_time, m.data, m.size);
        if (result.messages == 0 || m.log_time < result.first_log_time) result.first_log_time = m.log_time;
        result.last_log_time = std::max(result.last_log_time, m.log_time);
        ++result.messages;
        return true;
      });
      ++result.chunks;
    } catch (const McapError& e) {
      ++result.chunks_skipped;
      result.problems.push_back(e.what());
    }
  }
  writer.close();
  return result;
}

}  // namespace kestrel::recording
