#include "kestrel/cli/launch_checks.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "kestrel/common/config.hpp"

namespace kestrel::cli {
namespace {

// A process's parameters as it will read them: its file with its --set overrides applied.
struct ProcessParameters {
  std::string process;  // the launch's name for it
  std::string file;
  Config config;
  double number(const std::string& key) const { return config.get<double>(key); }
  std::string where(const std::string& key) const { return process + " " + key + " (" + file + ")"; }
};

std::optional<ProcessParameters> parameters_of(const ProcessSpec& p, const std::string& component,
                                               const std::string& config_dir) {
  const std::string binary = std::filesystem::path(p.command.at(0)).filename().string();
  if (binary != "kestrel-" + std::string(component == "fc_bridge" ? "fc-bridge" : component)) return std::nullopt;
  std::string file;
  std::vector<std::string> sets;
  for (std::size_t i = 1; i < p.command.size(); ++i) {
    const std::string& a = p.command[i];
    const bool has_next = i + 1 < p.command.size();
    if (a == "--config" && has_next) file = p.command[++i];
    else if (a.rfind("--config=", 0) == 0) file = a.substr(9);
    else if (a == "--set" && has_next) sets.push_back(p.command[++i]);
    else if (a.rfind("--set=", 0) == 0) sets.push_back(a.substr(6));
  }
  if (file.empty()) {
    const auto env = p.env.find("KESTREL_CONFIG_DIR");
    file = (std::filesystem::path(env != p.env.end() ? env->second : config_dir) / (component + ".yaml")).string();
  }
  ProcessParameters out{p.name, file, Config::from_file(file)};
  for (const auto& s : sets) out.config.apply_override(s);
  return out;
}

std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

void check_cross_process_rules(const LaunchFile& file, const std::string& config_dir) {
  std::optional<ProcessParameters> planner, bridge;
  for (const auto& p : file.processes) {
    if (p.command.empty()) continue;
    if (!planner) planner = parameters_of(p, "planner", config_dir);
    if (!bridge) bridge = parameters_of(p, "fc_bridge", config_dir);
  }
  if (!planner || !bridge) return;

  std::string broken;
  const auto rule = [&](bool holds, const std::string& left, double left_value, const char* relation,
                        const std::string& right, double right_value, const std::string& why) {
    if (holds) return;
    broken += (broken.empty() ? "" : "\n") + left + " = " + number_text(left_value) + " must be " + relation + " " +
              right + " = " + number_text(right_value) + ": " + why;
  };
  const double tolerance = planner->number("optimization.feasibility_tolerance");
  const double bridge_accel = bridge->number("trajectory.max_acceleration_mps2");
  const double brake_accel = planner->number("emergency.max_control_acceleration_mps2");
  rule(brake_accel < bridge_accel, planner->where("emergency.max_control_acceleration_mps2"), brake_accel, "below",
       bridge->where("trajectory.max_acceleration_mps2"), bridge_accel,
       "the bridge refuses a trajectory whose acceleration control points exceed its limit, so it would refuse the "
       "planner's brakes");
  const double accel = planner->number("limits.max_acceleration_mps2") * tolerance;
  rule(accel <= bridge_accel, planner->where("limits.max_acceleration_mps2") + " x optimization.feasibility_tolerance",
       accel, "at most", bridge->where("trajectory.max_acceleration_mps2"), bridge_accel,
       "the optimiser lets a curve exceed its limit by the tolerance, and the bridge would refuse it");
  const double speed = planner->number("limits.max_velocity_mps") * tolerance;
  const double bridge_speed = bridge->number("trajectory.max_velocity_mps");
  rule(speed <= bridge_speed, planner->where("limits.max_velocity_mps") + " x optimization.feasibility_tolerance", speed,
       "at most", bridge->where("trajectory.max_velocity_mps"), bridge_speed,
       "the optimiser lets a curve exceed its limit by the tolerance, and the bridge would refuse it");
  if (!broken.empty()) throw ConfigError(file.path + ": the planner and the flight-controller bridge disagree:\n" + broken);
}

}  // namespace kestrel::cli
