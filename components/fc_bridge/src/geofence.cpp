#include "kestrel/fc/geofence.hpp"

#include <stdexcept>

namespace kestrel::fc {

void Geofence::validate() const {
  if (!min_m.allFinite() || !max_m.allFinite()) throw std::invalid_argument("geofence: bounds must be finite");
  if (!(min_m.array() < max_m.array()).all()) throw std::invalid_argument("geofence: min must be below max on every axis");
}

}  // namespace kestrel::fc
