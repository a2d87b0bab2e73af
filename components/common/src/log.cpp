#include "kestrel/common/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace kestrel {

void init_logging(const std::string& component, const std::string& level) {
  const std::string name = "kestrel." + component;
  spdlog::drop(name);
  // stderr, so stdout stays free for what a command prints as its result (CLI, reports).
  auto logger = spdlog::stderr_color_mt(name);
  logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e [" + component + "] %l: %v");
  logger->set_level(spdlog::level::from_str(level == "warning" ? "warn" : level));
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace kestrel
