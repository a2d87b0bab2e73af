#include "bt_format.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace kestrel::mapping {
namespace {

constexpr const char* kBinaryHeader = "# Octomap OcTree binary file";
constexpr int kTreeDepth = 16;

struct NodeWalk {
  const std::string& bytes;
  std::size_t pos;
  std::size_t nodes = 0;
  std::string error;

  // Reads the node whose child codes start at pos; depth of that node (root = 0).
  bool node(int depth) {
    if (pos + 2 > bytes.size()) {
      error = "truncated node data at byte " + std::to_string(pos);
      return false;
    }
    const auto lo = static_cast<std::uint8_t>(bytes[pos]);
    const auto hi = static_cast<std::uint8_t>(bytes[pos + 1]);
    pos += 2;
    ++nodes;
    bool has_children[8];
    for (int i = 0; i < 8; ++i) {
      const std::uint8_t byte = i < 4 ? lo : hi;
      const int j = i % 4;
      const bool b0 = (byte >> (2 * j)) & 1u;
      const bool b1 = (byte >> (2 * j + 1)) & 1u;
      has_children[i] = b0 && b1;
      if (b0 != b1) ++nodes;  // a free (10) or occupied (01) leaf
      if (has_children[i] && depth + 1 >= kTreeDepth) {
        error = "node below depth " + std::to_string(kTreeDepth) + " at byte " + std::to_string(pos - 2);
        return false;
      }
    }
    for (int i = 0; i < 8; ++i) {
      if (has_children[i] && !node(depth + 1)) return false;
    }
    return true;
  }
};

}  // namespace

std::string check_bt(const std::string& bytes, BtHeader* header) {
  std::istringstream in(bytes);
  std::string line;
  if (!std::getline(in, line) || line.compare(0, std::string(kBinaryHeader).size(), kBinaryHeader) != 0) {
    return "not an OctoMap binary file: the first line is not '" + std::string(kBinaryHeader) + "'";
  }
  BtHeader h;
  bool data = false;
  while (!data && std::getline(in, line)) {
    std::istringstream words(line);
    std::string token;
    if (!(words >> token) || token[0] == '#') continue;
    if (token == "data") {
      data = true;
    } else if (token == "id") {
      words >> h.id;
    } else if (token == "size") {
      long long size = -1;
      if (!(words >> size) || size < 0) return "header: bad 'size' line '" + line + "'";
      h.size = static_cast<std::size_t>(size);
    } else if (token == "res") {
      if (!(words >> h.resolution_m)) return "header: bad 'res' line '" + line + "'";
    }  // other keywords are skipped, as OctoMap does
  }
  if (!data) return "header has no 'data' line (file truncated?)";
  if (h.id != "OcTree") return "tree type '" + h.id + "' is not OcTree";
  if (!(std::isfinite(h.resolution_m) && h.resolution_m > 0.0)) return "header: resolution is not positive";
  const std::streamoff offset = in.tellg();
  h.data_offset = offset < 0 ? bytes.size() : static_cast<std::size_t>(offset);
  if (h.size > 0) {
    NodeWalk walk{bytes, h.data_offset, 0, {}};
    if (!walk.node(0)) return walk.error;
    if (walk.nodes != h.size) {
      return "header says " + std::to_string(h.size) + " nodes, the data holds " + std::to_string(walk.nodes);
    }
    if (walk.pos != bytes.size()) {
      return std::to_string(bytes.size() - walk.pos) + " unexpected bytes after the tree";
    }
  } else if (h.data_offset != bytes.size()) {
    return "header says 0 nodes but data follows";
  }
  *header = h;
  return {};
}

}  // namespace kestrel::mapping
