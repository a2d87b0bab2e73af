// The entry point of every Kestrel process: parses the common flags, loads the component's
// YAML parameters, joins DDS, runs the component until SIGINT/SIGTERM, and turns every
// start-up failure into one line on stderr and a non-zero exit:
//   2  configuration error (missing, unknown or ill-typed key; bad flag)
//   3  start-up error (a second instance under the same name, an unusable DDS profile)
//   1  anything else the component threw
//
//   int main(int argc, char** argv) {
//     return kestrel::runtime::run_component(argc, argv, {"perception", "Dynamic perception (paper §III)",
//         [](Node& node, const kestrel::Config& config) { return std::make_shared<Perception>(node, config); }});
//   }
//
// Common flags: --config FILE (default <config dir>/<component>.yaml), --set key=value (repeatable),
// --vehicle NAME (env KESTREL_VEHICLE, default uav1), --domain N (env ROS_DOMAIN_ID, default 0),
// --dds-profile shm|udp|FILE (env KESTREL_DDS_PROFILE, default shm), --name INSTANCE, --log-level,
// and --print-params yaml|markdown for a component that declares its parameters.
// Every key of the parameter file must be read by start(): an unread key is an "unknown key" error.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
#include "kestrel/runtime/node.hpp"

namespace kestrel::runtime {

struct ExtraFlag {
  std::string name;  // "--frames"
  std::string help;
  std::string* value;  // set when given; keeps its initial value otherwise
};

struct ComponentSpec {
  std::string name;
  std::string summary;
  // Builds the component; the returned object lives until the loop stops. Throw
  // kestrel::ConfigError for bad parameters.
  std::function<std::shared_ptr<void>(Node& node, const Config& config)> start;
  bool has_config = true;  // false: no parameter file (test programs)
  std::vector<ExtraFlag> extra_flags;
  std::string binary;  // the executable's name in messages; default "kestrel-<name>"
  // The component's parameter declarations (common/parameters.hpp), described; when set,
  // --print-params yaml|markdown prints the shipped file or the README table and exits.
  std::function<ParameterDocs()> parameters;
};

int run_component(int argc, char** argv, const ComponentSpec& spec);

}  // namespace kestrel::runtime
