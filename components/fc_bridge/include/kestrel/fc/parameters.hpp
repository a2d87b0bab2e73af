// kestrel-fc-bridge's parameters, read from config/fc_bridge.yaml (every key required, every key
// documented there with meaning, unit and range) into the library's config structs. A missing,
// ill-typed or out-of-range key is a kestrel::ConfigError naming the file and the key.
#pragma once

#include <memory>
#include <string>

#include "kestrel/common/config.hpp"
#include "kestrel/fc/bridge_config.hpp"
#include "kestrel/mavlink/link.hpp"
#include "kestrel/mavlink/serial_link.hpp"
#include "kestrel/mavlink/udp_link.hpp"

namespace kestrel::fc {

enum class LinkKind { Udp, Serial };

struct LinkParameters {
  LinkKind kind = LinkKind::Udp;
  mavlink::UdpLinkConfig udp;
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

FcBridgeParameters load_parameters(const Config& config);

// Opens the configured link; throws std::runtime_error naming the device/address.
std::unique_ptr<mavlink::Link> open_link(const LinkParameters& link);

}  // namespace kestrel::fc
