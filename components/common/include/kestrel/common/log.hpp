// Logging set-up: one line per event, with the component's name, through spdlog.
//   2026-12-14T10:00:00.123 [perception] warning: frame 812 dropped: no pose within 50 ms
// Components then log with spdlog::info(...) etc. in their .cpp files.
#pragma once

#include <string>

namespace kestrel {

// level: trace, debug, info, warning, error. Safe to call more than once (the last wins).
void init_logging(const std::string& component, const std::string& level = "info");

}  // namespace kestrel
