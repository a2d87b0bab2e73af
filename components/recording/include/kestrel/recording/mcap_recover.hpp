// `kestrel bag recover`: a damaged file (truncated by a crash or a full disk, a chunk that fails
// its CRC, a corrupt summary) rewritten as a complete, indexed file with every message that can
// still be read.
#pragma once

#include <string>
#include <vector>

#include "kestrel/recording/mcap_writer.hpp"

namespace kestrel::recording {

struct RecoverResult {
  uint64_t messages = 0;        // written to the new file
  uint64_t chunks = 0;          // read from the old one
  uint64_t chunks_skipped = 0;  // could not be read (their problems are listed)
  uint64_t first_log_time = 0, last_log_time = 0;
  std::string damage;           // where the old file stops being readable ("" if it does not)
  std::vector<std::string> problems;
};

// Reads `in` (scanning it when its summary is missing or bad) and writes `out` with the same
// header, schemas, channels and messages, in the order they were read. Throws McapError when `in`
// is not MCAP at all or `out` cannot be written.
RecoverResult recover(const std::string& in, const std::string& out, const McapWriterOptions& options);

}  // namespace kestrel::recording
