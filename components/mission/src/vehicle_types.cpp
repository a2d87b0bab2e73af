#include "kestrel/mission/vehicle_types.hpp"

namespace kestrel::mission {

const char* to_string(VehicleCommandKind c) {
  switch (c) {
    case VehicleCommandKind::kArm: return "ARM";
    case VehicleCommandKind::kDisarm: return "DISARM";
    case VehicleCommandKind::kTakeoff: return "TAKEOFF";
    case VehicleCommandKind::kLand: return "LAND";
    case VehicleCommandKind::kHold: return "HOLD";
    case VehicleCommandKind::kStartFollowing: return "START_FOLLOWING";
    case VehicleCommandKind::kStopFollowing: return "STOP_FOLLOWING";
  }
  return "?";
}

}  // namespace kestrel::mission
