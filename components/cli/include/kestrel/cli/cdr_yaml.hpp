// Prints a CDR-encoded sample (XCDR1, as Fast DDS 2.9 and ROS 2 put it on the wire:
// 4-byte encapsulation header, then fields aligned to their size relative to its end) as
// readable YAML, driven by the message schema.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "kestrel/cli/idl_schema.hpp"

namespace kestrel::cli {

struct YamlOptions {
  // Sequences and arrays of numbers longer than this print their first elements and a count.
  std::size_t max_array_items = 16;
};

class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws CdrError if the bytes end early or the type is unknown.
std::string cdr_to_yaml(const Schema& schema, const std::string& type_name, const std::vector<uint8_t>& cdr,
                        const YamlOptions& options = {});

}  // namespace kestrel::cli
