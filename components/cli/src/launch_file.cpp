#include "kestrel/cli/launch_file.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "kestrel/common/config.hpp"

namespace kestrel::cli {

namespace {

std::string substitute(const std::string& text, const std::map<std::string, std::string>& vars, const Config& at,
                       const std::string& key) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    auto open = text.find("${", i);
    if (open == std::string::npos) {
      out += text.substr(i);
      break;
    }
    auto close = text.find('}', open);
    if (close == std::string::npos) at.fail(key, "unterminated ${ in '" + text + "'");
    out += text.substr(i, open - i);
    std::string name = text.substr(open + 2, close - open - 2);
    auto it = vars.find(name);
    if (it == vars.end()) at.fail(key, "'${" + name + "}' is not an argument of this launch file (add it under args)");
    out += it->second;
    i = close + 1;
  }
  return out;
}

std::map<std::string, std::string> read_env(const Config& c, const std::string& key,
                                            const std::map<std::string, std::string>& vars) {
  std::map<std::string, std::string> env;
  if (!c.has(key)) return env;
  Config e = c.child(key);
  for (const auto& k : e.keys()) env[k] = substitute(e.get<std::string>(k), vars, e, k);
  return env;
}

}  // namespace

LaunchFile load_launch_file(const std::string& path, const std::map<std::string, std::string>& arg_overrides,
                            const std::string& config_dir, const std::string& bin_dir) {
  Config c = Config::from_file(path);
  LaunchFile file;
  file.path = path;
  file.description = c.has("description") ? c.get<std::string>("description") : "";

  std::map<std::string, std::string> vars = {{"config_dir", config_dir}, {"bin_dir", bin_dir}};
  std::set<std::string> declared;
  if (c.has("args")) {
    Config args = c.child("args");
    for (const auto& k : args.keys()) {
      vars[k] = args.get<std::string>(k);
      declared.insert(k);
    }
  }
  for (const auto& kv : arg_overrides) {
    if (!declared.count(kv.first)) {
      std::string list;
      for (const auto& d : declared) list += (list.empty() ? "" : ", ") + d;
      throw ConfigError("--arg " + kv.first + ": " + path + " has no such argument" +
                        (list.empty() ? " (it takes none)" : " (it takes: " + list + ")"));
    }
    vars[kv.first] = kv.second;
  }
  auto common_env = read_env(c, "env", vars);

  std::set<std::string> names;
  for (const Config& p : c.list("processes")) {
    ProcessSpec spec;
    spec.name = p.get<std::string>("name");
    if (!names.insert(spec.name).second) p.fail("name", "two processes are named '" + spec.name + "'");
    for (const auto& word : p.get<std::vector<std::string>>("command")) {
      spec.command.push_back(substitute(word, vars, p, "command"));
    }
    if (spec.command.empty()) p.fail("command", "empty command");
    spec.required = p.has("required") ? p.get<bool>("required") : true;
    spec.exit_with = p.has("exit_with") ? p.get<bool>("exit_with") : false;
    spec.delay_s = p.has("delay_s") ? p.get_double("delay_s", 0.0, 600.0) : 0.0;
    spec.env = common_env;
    for (const auto& kv : read_env(p, "env", vars)) spec.env[kv.first] = kv.second;
    spec.ready_when = p.has("ready_when") ? substitute(p.get<std::string>("ready_when"), vars, p, "ready_when") : "";
    spec.ready_timeout_s = p.has("ready_timeout_s") ? p.get_double("ready_timeout_s", 0.1, 600.0) : 30.0;
    spec.stop_last = p.has("stop_last") ? p.get<bool>("stop_last") : false;
    if (p.has("enabled")) {
      const std::string enabled = substitute(p.get<std::string>("enabled"), vars, p, "enabled");
      if (enabled != "true" && enabled != "false") p.fail("enabled", "expected true or false, got '" + enabled + "'");
      if (enabled == "false") continue;
    }
    file.processes.push_back(std::move(spec));
  }
  if (file.processes.empty()) throw ConfigError(path + ": key 'processes': no processes to launch");
  c.finish();
  return file;
}

void resolve_binaries(LaunchFile* file, const std::string& bin_dir) {
  namespace fs = std::filesystem;
  auto executable = [](const fs::path& p) { return ::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p); };
  for (auto& p : file->processes) {
    std::string& bin = p.command[0];
    if (bin.find('/') != std::string::npos) {
      if (!executable(bin)) {
        throw ConfigError(file->path + ": process '" + p.name + "': " + bin + " does not exist or is not executable");
      }
      continue;
    }
    std::vector<fs::path> dirs = {bin_dir};
    if (const char* path = std::getenv("PATH")) {
      std::stringstream ss(path);
      std::string d;
      while (std::getline(ss, d, ':'))
        if (!d.empty()) dirs.emplace_back(d);
    }
    bool found = false;
    for (const auto& d : dirs) {
      if (executable(d / bin)) {
        bin = (d / bin).string();
        found = true;
        break;
      }
    }
    if (!found) {
      throw ConfigError(file->path + ": process '" + p.name + "': binary '" + bin + "' not found in " + bin_dir +
                        " or PATH (is it built? run tools/setup)");
    }
  }
}

}  // namespace kestrel::cli
