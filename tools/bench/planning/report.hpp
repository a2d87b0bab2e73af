// JSON and Markdown for the planner's scenario benchmark (Table II and the mixed scenarios).
#pragma once

#include <string>
#include <vector>

#include "closed_loop.hpp"

namespace kestrel::bench {

struct ConfigurationResult {
  std::string scenario;
  std::string variant;  // "full" or "no_dynamic_terms"
  std::vector<LoopResult> runs;
};

struct ReportContext {
  std::string config_path;
  std::string tracker;
  std::string notes;
  double min_altitude_m = 0.0, max_altitude_m = 0.0;
  double inflation_m = 0.0;
  std::string load_average;  // /proc/loadavg before and after: the machine is shared
};

std::string to_json(const std::vector<ConfigurationResult>& results, const ReportContext& ctx);
std::string to_markdown(const std::vector<ConfigurationResult>& results, const ReportContext& ctx);

}  // namespace kestrel::bench
