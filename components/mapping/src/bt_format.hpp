// A structural check of an OctoMap binary (.bt) file before OctoMap reads it (private).
// OctoMap's reader trusts its input: a truncated or corrupt file makes it read past the end
// and recurse without bound. This walks the same layout with every bound checked.
#pragma once

#include <cstddef>
#include <string>

namespace kestrel::mapping {

struct BtHeader {
  std::string id;
  std::size_t size = 0;  // nodes
  double resolution_m = 0.0;
  std::size_t data_offset = 0;
};

// Empty if `bytes` is a complete, well-formed .bt file (then *header is filled), else the reason.
std::string check_bt(const std::string& bytes, BtHeader* header);

}  // namespace kestrel::mapping
