// What DDS discovery has seen: participants (with the component and host they announce)
// and their topic endpoints. Filled only when NodeOptions::track_discovery is set (CLI).
#pragma once

#include <string>
#include <vector>

namespace kestrel::runtime {

class Node;

struct DiscoveredParticipant {
  std::string guid_prefix;
  std::string name;       // "kestrel/<vehicle>/<instance>" for Kestrel processes
  std::string component;  // announced property kestrel.component ("" if not Kestrel)
  std::string host;       // announced property kestrel.host
  std::string pid;
  bool alive = true;
};

struct DiscoveredEndpoint {
  std::string topic;  // wire name, "rt/uav1/vehicle/odometry"
  std::string type;   // DDS type name
  bool writer = true;
  std::string participant_guid_prefix;
  bool alive = true;
};

std::vector<DiscoveredParticipant> discovered_participants(Node& node);
std::vector<DiscoveredEndpoint> discovered_endpoints(Node& node);

}  // namespace kestrel::runtime
