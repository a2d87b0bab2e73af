#include "kestrel/runtime/discovery.hpp"

#include "kestrel/runtime/node.hpp"
#include "participant.hpp"

namespace kestrel::runtime {

std::vector<DiscoveredParticipant> discovered_participants(Node& node) { return node.participant().participants(); }
std::vector<DiscoveredEndpoint> discovered_endpoints(Node& node) { return node.participant().endpoints(); }

}  // namespace kestrel::runtime
