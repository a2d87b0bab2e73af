#include "kestrel/runtime/discovery.hpp"

#include "kestrel/runtime/node.hpp"
#include "participant.hpp"

namespace kestrel::runtime {

std::vector<DiscoveredParticipant> discovered_participants(Node& node) {
  std::vector<DiscoveredParticipant> out;
  for (auto* p : node.participants()) {
    auto v = p->participants();
    out.insert(out.end(), v.begin(), v.end());
  }
  return out;
}

std::vector<DiscoveredEndpoint> discovered_endpoints(Node& node) {
  std::vector<DiscoveredEndpoint> out;
  for (auto* p : node.participants()) {
    auto v = p->endpoints();
    out.insert(out.end(), v.begin(), v.end());
  }
  return out;
}

}  // namespace kestrel::runtime
