#include "kestrel/runtime/component.hpp"

#include <CLI/CLI.hpp>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include <spdlog/spdlog.h>

#include "kestrel/common/log.hpp"
#include "kestrel/common/parameter_docs.hpp"
#include "kestrel/common/paths.hpp"

namespace kestrel::runtime {

namespace fs = std::filesystem;

namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return (v != nullptr && *v) ? std::string(v) : fallback;
}

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

// SIGINT/SIGTERM are blocked in every thread (Fast DDS's included, since they inherit the
// mask) and taken here with sigwait, so stopping is ordinary code, not a signal handler.
// A second signal while stopping exits at once.
void start_signal_thread(Node* node) {
  std::thread([node] {
    const sigset_t set = stop_signals();
    int count = 0;
    while (true) {
      int sig = 0;
      if (sigwait(&set, &sig) != 0) continue;
      if (++count > 1) _exit(128 + sig);
      spdlog::info("{} received, stopping", sig == SIGINT ? "SIGINT" : "SIGTERM");
      node->request_stop(0);
    }
  }).detach();
}

// What the common flags (and their environment variables) ask for.
struct CommandLine {
  std::string config_file;
  std::vector<std::string> overrides;
  NodeOptions options;
  std::string domain;
  std::string log_level = "info";
  std::string print_params;
  std::string clock;  // system or recorded
};

void add_common_flags(CLI::App& app, const ComponentSpec& spec, CommandLine* cl) {
  cl->options.component = spec.name;
  cl->options.vehicle = env_or("KESTREL_VEHICLE", "uav1");
  cl->options.dds_profile = env_or("KESTREL_DDS_PROFILE", "shm");
  cl->domain = env_or("ROS_DOMAIN_ID", "0");
  if (spec.has_config) {
    app.add_option("--config", cl->config_file, "parameter file (default <config dir>/" + spec.name + ".yaml)");
    app.add_option("--set", cl->overrides, "override a parameter: key=value (repeatable)");
  }
  if (spec.parameters) {
    app.add_option("--print-params", cl->print_params,
                   "print the declared parameters (defaults, units, ranges, meanings) as the shipped YAML file or "
                   "as the README's Markdown table, and exit")
        ->check(CLI::IsMember({"yaml", "markdown"}));
  }
  app.add_option("--vehicle", cl->options.vehicle, "vehicle namespace: topics are rt/<vehicle>/... (env KESTREL_VEHICLE)");
  app.add_option("--domain", cl->domain, "DDS domain id (env ROS_DOMAIN_ID)");
  app.add_option("--dds-profile", cl->options.dds_profile, "shm, udp or a Fast DDS XML file (env KESTREL_DDS_PROFILE)");
  app.add_option("--name", cl->options.instance, "instance name in system/health (default " + spec.name + ")");
  cl->clock = env_or("KESTREL_CLOCK", "system");
  app.add_option("--clock", cl->clock,
                 "system, or recorded: run on the clock a replay publishes (kestrel play --clock; env KESTREL_CLOCK)")
      ->check(CLI::IsMember({"system", "recorded"}));
  app.add_option("--log-level", cl->log_level, "trace, debug, info, warning, error");
  for (const auto& f : spec.extra_flags) app.add_option(f.name, *f.value, f.help);
}

// The DDS domain id: an integer in [0, 232], all of the text.
bool parse_domain(const std::string& domain, int* id) {
  try {
    std::size_t used = 0;
    *id = std::stoi(domain, &used);
    return used == domain.size() && *id >= 0 && *id <= 232;
  } catch (const std::exception&) {
    return false;
  }
}

// Loads the parameters, joins DDS, starts the component and spins until stopped; every
// start-up failure becomes one line on stderr and the exit code component.hpp lists.
int run_node(const ComponentSpec& spec, CommandLine& cl, const std::string& binary) {
  try {
    Config config = Config::from_string("{}", "(no parameters)");
    if (spec.has_config) {
      if (cl.config_file.empty()) cl.config_file = (fs::path(cl.options.config_dir) / (spec.name + ".yaml")).string();
      config = Config::from_file(cl.config_file);
      for (const auto& o : cl.overrides) config.apply_override(o);
    }
    Node node(cl.options);
    start_signal_thread(&node);
    std::shared_ptr<void> component = spec.start(node, config);
    config.finish();
    spdlog::info("started (vehicle {}, domain {}, dds profile {})", cl.options.vehicle, cl.options.domain_id,
                 cl.options.dds_profile);
    int code = node.spin();
    component.reset();
    spdlog::info("stopped");
    return code;
  } catch (const ConfigError& e) {
    std::cerr << binary << ": " << e.what() << "\n";
    return 2;
  } catch (const StartupError& e) {
    std::cerr << binary << ": " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << binary << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int run_component(int argc, char** argv, const ComponentSpec& spec) {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  const std::string binary = spec.binary.empty() ? "kestrel-" + spec.name : spec.binary;
  CLI::App app{spec.summary, binary};
  CommandLine cl;
  add_common_flags(app, spec, &cl);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << binary << ": " << e.what() << " (see --help)\n";
    return 2;
  }

  if (!cl.print_params.empty()) {
    const ParameterDocs docs = spec.parameters();
    std::cout << (cl.print_params == "yaml" ? render_parameters_yaml(docs) : render_parameters_markdown(docs));
    return 0;
  }
  init_logging(cl.options.instance.empty() ? spec.name : cl.options.instance, cl.log_level);
  if (!parse_domain(cl.domain, &cl.options.domain_id)) {
    std::cerr << binary << ": domain id '" << cl.domain << "' is not an integer in [0, 232]\n";
    return 2;
  }
  cl.options.config_dir = find_config_dir();
  cl.options.recorded_clock = cl.clock == "recorded";
  try {
    cl.options.wait_for_recorder_s = parse_wait_for_recorder(env_or("KESTREL_WAIT_FOR_RECORDER", ""));
  } catch (const StartupError& e) {
    std::cerr << binary << ": " << e.what() << "\n";
    return 2;
  }
  return run_node(spec, cl, binary);
}

}  // namespace kestrel::runtime
