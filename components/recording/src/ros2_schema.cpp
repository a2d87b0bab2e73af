#include "kestrel/recording/ros2_schema.hpp"

#include <regex>
#include <set>
#include <stdexcept>
#include <unordered_set>
#include <utility>
#include <vector>

namespace kestrel::idl {
const std::vector<std::pair<std::string_view, std::string_view>>& embedded_sources();
const std::vector<std::pair<std::string_view, std::string_view>>& embedded_ros2msg();
}  // namespace kestrel::idl

namespace kestrel::recording {

namespace {

// The patterns rosbag2 finds dependencies with (std::regex, ECMAScript, as rosbag2_cpp uses):
// a field's type at the start of a line of a .msg ("geometry_msgs/Pose pose", "float64[36] covariance"),
// and an #include of an .idl.
const std::regex& msg_field_type() {
  static const std::regex re(R"((?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+)");
  return re;
}
const std::regex& idl_include() {
  static const std::regex re(R"((?:^|\n)#include\s+(?:"|<)([a-zA-Z0-9_/]+)\.idl(?:"|>))");
  return re;
}

const std::string& separator() {
  static const std::string s = std::string(80, '=') + "\n";
  return s;
}

std::string package_of(const std::string& name) { return name.substr(0, name.find('/')); }

std::set<std::string> msg_dependencies(const std::string& text, const std::string& package) {
  static const std::unordered_set<std::string> primitives = {"bool",  "byte",   "char",  "float32", "float64",
                                                             "int8",  "uint8",  "int16", "uint16",  "int32",
                                                             "uint32", "int64", "uint64", "string"};
  std::set<std::string> deps;
  for (std::sregex_iterator it(text.begin(), text.end(), msg_field_type()), end; it != end; ++it) {
    std::string type = (*it)[1];
    if (primitives.count(type) > 0) continue;
    deps.insert(type.find('/') == std::string::npos ? package + "/" + type : type);
  }
  return deps;
}

std::set<std::string> idl_dependencies(const std::string& text) {
  std::set<std::string> deps;
  for (std::sregex_iterator it(text.begin(), text.end(), idl_include()), end; it != end; ++it) deps.insert((*it)[1]);
  return deps;
}

// rosbag2's recursion: each definition's text, then each dependency not yet written, depth first.
std::string append_recursive(const std::string& name, const char* kind, bool msg, const DefinitionLookup& lookup,
                             std::set<std::string>* seen, int depth) {
  if (depth <= 0) throw std::runtime_error("definitions nest too deep resolving " + name);
  const std::optional<std::string> text = lookup(name);
  if (!text) throw std::runtime_error(std::string("no ") + (msg ? ".msg" : ".idl") + " definition of " + name);
  std::string out = *text;
  const std::set<std::string> deps = msg ? msg_dependencies(*text, package_of(name)) : idl_dependencies(*text);
  for (const auto& dep : deps) {
    if (!seen->insert(dep).second) continue;
    out += "\n" + separator() + kind + dep + "\n" + append_recursive(dep, kind, msg, lookup, seen, depth - 1);
  }
  return out;
}

// "std_msgs/Header" or "std_msgs/msg/Header" -> "std_msgs/msg/Header" + extension.
std::string file_of(const std::string& name, const char* extension) {
  const auto first = name.find('/');
  const bool has_namespace = name.find('/', first + 1) != std::string::npos;
  return (has_namespace ? name : name.substr(0, first) + "/msg" + name.substr(first)) + extension;
}

std::optional<std::string> find_embedded(const std::vector<std::pair<std::string_view, std::string_view>>& files,
                                         const std::string& path) {
  for (const auto& [file, text] : files) {
    if (file == path) return std::string(text);
  }
  return std::nullopt;
}

}  // namespace

std::string concatenate_ros2msg(const std::string& type, const DefinitionLookup& msg_files) {
  std::set<std::string> seen;
  return append_recursive(type, "MSG: ", true, msg_files, &seen, 50);
}

std::string concatenate_ros2idl(const std::string& type, const DefinitionLookup& idl_files) {
  std::set<std::string> seen;
  return separator() + "IDL: " + type + "\n" + append_recursive(type, "IDL: ", false, idl_files, &seen, 50);
}

std::string strip_include_guards(std::string_view idl) {
  std::string out;
  std::size_t pos = 0;
  while (pos < idl.size()) {
    std::size_t end = idl.find('\n', pos);
    if (end == std::string_view::npos) end = idl.size() - 1;
    const std::string_view line = idl.substr(pos, end + 1 - pos);
    const std::size_t first = line.find_first_not_of(" \t");
    const std::string_view word = first == std::string_view::npos ? std::string_view() : line.substr(first);
    const bool guard = word.rfind("#ifndef", 0) == 0 || word.rfind("#define", 0) == 0 || word.rfind("#endif", 0) == 0;
    if (!guard) out += line;
    pos = end + 1;
  }
  return out;
}

SchemaText schema_for(const std::string& ros_type) {
  const auto& msgs = kestrel::idl::embedded_ros2msg();
  if (find_embedded(msgs, file_of(ros_type, ".msg"))) {
    return {ros_type, "ros2msg", concatenate_ros2msg(ros_type, [&](const std::string& name) {
              return find_embedded(msgs, file_of(name, ".msg"));
            })};
  }
  const auto& idls = kestrel::idl::embedded_sources();
  if (find_embedded(idls, file_of(ros_type, ".idl"))) {
    return {ros_type, "ros2idl", concatenate_ros2idl(ros_type, [&](const std::string& name) {
              auto text = find_embedded(idls, file_of(name, ".idl"));
              if (text) *text = strip_include_guards(*text);
              return text;
            })};
  }
  throw std::runtime_error("no message definition of " + ros_type + " (neither ros2msg/" + file_of(ros_type, ".msg") +
                           " nor idl/" + file_of(ros_type, ".idl") + ")");
}

}  // namespace kestrel::recording
