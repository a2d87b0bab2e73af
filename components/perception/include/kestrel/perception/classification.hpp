// A track's dynamic/static class over time (paper §III-B, last paragraph): the voting of
// each frame gives dynamic, static or undecided (too few points could vote); the class
// becomes final only when every decided result over the last horizon_s (t_h) agrees, and
// stays what it last became final as until a new unanimous run of horizon_s says otherwise
// (a person who stops is static after t_h, and dynamic again t_h after walking off) — unless
// sticky_dynamic: then a track once dynamic stays dynamic (a person who stops will walk on;
// the planner keeps an ellipsoid with the velocity falling to zero instead of a map blob).
#pragma once

#include "kestrel/perception/types.hpp"

namespace kestrel::perception {

class ClassState {
 public:
  // result: kDynamic, kStatic or kUnknown (undecided: ignored).
  void add(PointClass result, double stamp_s, double horizon_s, bool sticky_dynamic = false);

  PointClass current() const { return final_; }  // kUnknown until the first final class
  bool is_final() const { return final_ != PointClass::kUnknown; }
  PointClass last_result() const { return last_; }
  // A track found again after being lost may have been found on something else: its dynamic
  // class must be earned again by the votes (the paper's rule) until it is re-confirmed.
  void doubt() { doubted_ = true; }

 private:
  bool sticks() const { return final_ == PointClass::kDynamic && !doubted_; }

  PointClass final_ = PointClass::kUnknown;
  bool doubted_ = false;
  PointClass run_ = PointClass::kUnknown;
  PointClass last_ = PointClass::kUnknown;
  double run_start_s_ = 0.0;
};

}  // namespace kestrel::perception
