#include "kestrel/recording/bag_info.hpp"

#include <ctime>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace kestrel::recording {

std::string human_bytes(uint64_t bytes) {
  char b[32];
  if (bytes < 1024) {
    std::snprintf(b, sizeof(b), "%llu B", static_cast<unsigned long long>(bytes));
  } else if (bytes < (1u << 20)) {
    std::snprintf(b, sizeof(b), "%.1f KiB", static_cast<double>(bytes) / 1024.0);
  } else if (bytes < (1ull << 30)) {
    std::snprintf(b, sizeof(b), "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  } else {
    std::snprintf(b, sizeof(b), "%.2f GiB", static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0));
  }
  return b;
}

std::string describe_time(uint64_t ns) {
  const std::time_t sec = static_cast<std::time_t>(ns / 1000000000ull);
  const unsigned long frac = static_cast<unsigned long>(ns % 1000000000ull);
  std::tm tm{};
  gmtime_r(&sec, &tm);
  char date[32], b[96];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M:%S", &tm);
  std::snprintf(b, sizeof(b), "%s.%09lu UTC (%lld.%09lu)", date, frac, static_cast<long long>(sec), frac);
  return b;
}

std::string bag_info_text(const McapReader& file) {
  const McapStatistics& s = file.statistics();
  const double duration_s = s.message_count > 0 ? 1e-9 * static_cast<double>(s.message_end_time - s.message_start_time) : 0.0;
  std::map<std::string, std::pair<uint64_t, uint64_t>> sizes;  // compression -> (compressed, uncompressed)
  for (const auto& c : file.chunk_indexes()) {
    auto& z = sizes[c.compression.empty() ? "none" : c.compression];
    z.first += c.compressed_size;
    z.second += c.uncompressed_size;
  }
  std::ostringstream o;
  char line[256];
  o << "Files:             " << file.path() << "\n";
  o << "Bag size:          " << human_bytes(file.file_size()) << "\n";
  o << "Storage id:        mcap (profile '" << file.header().profile << "', written by " << file.header().library << ")\n";
  std::snprintf(line, sizeof(line), "%.9fs", duration_s);
  o << "Duration:          " << line << "\n";
  if (s.message_count > 0) {
    o << "Start:             " << describe_time(s.message_start_time) << "\n";
    o << "End:               " << describe_time(s.message_end_time) << "\n";
  }
  o << "Messages:          " << s.message_count << "\n";
  o << "Chunks:            " << file.chunk_indexes().size();
  for (const auto& [name, z] : sizes) {
    std::snprintf(line, sizeof(line), ", %s %s -> %s (x%.2f)", name.c_str(), human_bytes(z.second).c_str(),
                  human_bytes(z.first).c_str(), z.first > 0 ? static_cast<double>(z.second) / static_cast<double>(z.first) : 0.0);
    o << line;
  }
  o << "\n";
  o << "Index:             "
    << (file.indexed() ? "summary with chunk indexes and statistics" : "none usable, read by scanning: " + file.summary_problem())
    << "\n";
  if (!file.damage().empty()) {
    o << "Damage:            offset " << file.damage_offset() << ": " << file.damage() << "\n";
  }
  std::set<std::string> encodings;
  for (const auto& [id, schema] : file.schemas()) encodings.insert(schema.encoding);
  std::string schema_list;
  for (const auto& e : encodings) schema_list += (schema_list.empty() ? "" : ", ") + e;
  o << "Schemas:           " << file.schemas().size() << (schema_list.empty() ? "" : " (" + schema_list + ")") << "\n";
  bool first = true;
  for (const auto& [id, c] : file.channels()) {
    const auto schema = file.schemas().find(c.schema_id);
    const auto count = s.channel_message_counts.find(id);
    const uint64_t n = count == s.channel_message_counts.end() ? 0 : count->second;
    std::snprintf(line, sizeof(line), "%.1f Hz", duration_s > 0 ? static_cast<double>(n) / duration_s : 0.0);
    o << (first ? "Topic information: " : "                   ") << "Topic: " << c.topic
      << " | Type: " << (schema == file.schemas().end() ? "?" : schema->second.name) << " | Count: " << n
      << " | Rate: " << line << " | Serialization Format: " << c.message_encoding
      << " | Schema: " << (schema == file.schemas().end() ? "none" : schema->second.encoding) << "\n";
    first = false;
  }
  return o.str();
}

}  // namespace kestrel::recording
