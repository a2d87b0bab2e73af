// The watch on a flight's components, against hand-made health reports and times.
#include <gtest/gtest.h>

#include "kestrel/mission/component_watch.hpp"

namespace kestrel::mission {
namespace {

TEST(ComponentWatch, NamesEachMissingComponentAndHow) {
  ComponentWatch w({"sim", "perception", "map", "planner"}, 3.0);
  EXPECT_EQ(w.missing(0.0), "sim (no health yet), perception (no health yet), map (no health yet), planner (no health yet)");
  w.on_health("sim", ComponentState::kRunning, "", 10.0);
  w.on_health("perception", ComponentState::kError, "no depth for 2.0 s", 10.0);
  w.on_health("map", ComponentState::kStopping, "", 10.0);
  w.on_health("planner", ComponentState::kDegraded, "odometry stale", 8.0);
  EXPECT_EQ(w.missing(11.5), "perception (in error: no depth for 2.0 s), map (stopping), planner (silent on system/health for 3.5 s)");
  w.on_health("perception", ComponentState::kRunning, "", 11.6);
  w.on_health("map", ComponentState::kRunning, "", 11.6);
  w.on_health("planner", ComponentState::kDegraded, "odometry stale", 11.6);  // degraded is alive
  w.on_health("someone_else", ComponentState::kError, "", 11.6);             // not required
  EXPECT_EQ(w.missing(12.0), "");
  EXPECT_EQ(w.missing(13.0), "sim (silent on system/health for 3.0 s)");  // the timeout is inclusive
}

TEST(ComponentWatch, RefusesANonPositiveTimeout) {
  EXPECT_THROW(ComponentWatch({"sim"}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::mission
