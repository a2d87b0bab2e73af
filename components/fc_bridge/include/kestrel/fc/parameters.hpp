// kestrel-fc-bridge's parameters: every key of config/fc_bridge.yaml is declared once
// (declare_parameters, parameters.cpp) with its unit, range and meaning and bound to the field it
// fills in the library's config structs; the field's initializer is its default. The loader, the
// shipped file and the README's table come from the same declarations. A missing, ill-typed or
// out-of-range key is a kestrel::ConfigError naming the file and the key.
#pragma once

#include <memory>
#include <string>

#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
#include "kestrel/fc/bridge_config.hpp"
#include "kestrel/mavlink/link.hpp"
#include "kestrel/mavlink/serial_link.hpp"
#include "kestrel/mavlink/udp_link.hpp"

namespace kestrel::fc {

enum class LinkKind { Udp, Serial };

struct LinkParameters {
  LinkKind kind = LinkKind::Udp;
  mavlink::UdpLinkConfig udp;  // udp.remote is computed from the two below
  // Where UDP frames go: PX4 SITL's offboard port on this host; an empty host replies to whoever
  // sent the last datagram (udp.remote unset).
  std::string remote_host = "127.0.0.1";
  int remote_port = 14580;
  mavlink::SerialLinkConfig serial;
  double reopen_interval_s = 1.0;  // serial: a dead device is reopened this often
};

struct SetpointLoopParameters {
  double rate_hz = 50.0;       // 50 or up to 100
  int realtime_priority = 0;   // 0: normal scheduling; 1..99: SCHED_FIFO at that priority
};

struct FcBridgeParameters {
  LinkParameters link;
  SetpointLoopParameters loop;
  BridgeConfig bridge;
  double status_period_s = 0.5;  // vehicle/status at least this often
};

// Every key of config/fc_bridge.yaml, bound to the fields of `p` (common/parameters.hpp).
void declare_parameters(ParameterDeclarations& d, FcBridgeParameters& p);
// Reads and checks every key (does not call Config::finish(): the caller does).
FcBridgeParameters load_parameters(const Config& config);
// The declared defaults, with the values derived from them (what config/fc_bridge.yaml ships).
FcBridgeParameters default_parameters();
// The declarations, for the shipped file and the README (kestrel-fc-bridge --print-params).
ParameterDocs fc_bridge_parameter_docs();

// Opens the configured link; throws std::runtime_error naming the device/address.
std::unique_ptr<mavlink::Link> open_link(const LinkParameters& link);

}  // namespace kestrel::fc
