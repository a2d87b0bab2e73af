// The main() of a test program (an integration judge or feeder) or of a process benchmark: a
// component with no parameter file, named kestrel-<name> in its messages, whose flags are strings
// (runtime::ExtraFlag); start(node) builds it once the flags are parsed and throws
// kestrel::ConfigError for a bad one (exit code 2, as run_component documents).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/runtime/component.hpp"

namespace kestrel::test {

inline int run_program(int argc, char** argv, const std::string& name, const std::string& summary,
                       std::vector<runtime::ExtraFlag> flags,
                       std::function<std::shared_ptr<void>(runtime::Node& node)> start) {
  runtime::ComponentSpec spec;
  spec.name = name;
  spec.summary = summary;
  spec.has_config = false;
  spec.extra_flags = std::move(flags);
  spec.start = [start = std::move(start)](runtime::Node& node, const Config&) { return start(node); };
  return runtime::run_component(argc, argv, spec);
}

// The number a flag's text starts with (std::stod); a ConfigError naming the flag when none does.
inline double number_flag(const std::string& text, const char* flag) {
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    throw ConfigError(std::string(flag) + " " + text + ": expected a number");
  }
}

}  // namespace kestrel::test
