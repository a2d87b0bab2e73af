#include "kestrel/perception/classification.hpp"

namespace kestrel::perception {

void ClassState::add(PointClass result, double stamp_s, double horizon_s, bool sticky_dynamic) {
  last_ = result;
  if (result == PointClass::kUnknown) return;
  if (result != run_) {
    run_ = result;
    run_start_s_ = stamp_s;
  }
  // A microsecond of slack: frame stamps 0.3 s apart must count as 0.3 s.
  if (sticky_dynamic && sticks()) return;
  if (stamp_s - run_start_s_ >= horizon_s - 1e-6) {
    final_ = run_;
    if (final_ == PointClass::kDynamic) doubted_ = false;  // earned again
  }
}

const char* to_string(PointClass c) {
  switch (c) {
    case PointClass::kUnknown: return "unknown";
    case PointClass::kStatic: return "static";
    case PointClass::kDynamic: return "dynamic";
  }
  return "?";
}

}  // namespace kestrel::perception
