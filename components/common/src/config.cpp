#include "kestrel/common/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

namespace kestrel {

struct Config::Document {
  std::string source;
  YAML::Node root;
  std::set<std::string> used;  // full paths of every key read (or marked)
};

struct Config::Node {
  YAML::Node yaml;
};

namespace {

std::string join(const std::string& prefix, const std::string& key) {
  if (prefix.empty()) return key;
  if (key.empty()) return prefix;
  return prefix + "." + key;
}

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  return "a map";
}

// True if `path` or one of its ancestors or descendants was read.
bool covered(const std::set<std::string>& used, const std::string& path) {
  for (auto it = used.lower_bound(path); it != used.end() && it->compare(0, path.size(), path) == 0; ++it) {
    if (it->size() == path.size() || (*it)[path.size()] == '.' || (*it)[path.size()] == '[') return true;
  }
  std::string p = path;
  while (true) {
    auto cut = p.find_last_of(".[");
    if (cut == std::string::npos) return false;
    p = p.substr(0, cut);
    if (used.count(p)) return true;
  }
}

void find_unused(const YAML::Node& n, const std::string& path, const std::set<std::string>& used,
                 std::string* first) {
  if (!first->empty()) return;
  if (n.IsMap()) {
    if (n.size() == 0 && !path.empty() && !covered(used, path)) *first = path;
    for (const auto& kv : n) find_unused(kv.second, join(path, kv.first.Scalar()), used, first);
  } else if (n.IsSequence() && n.size() > 0 && n[0].IsMap()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      find_unused(n[i], path + "[" + std::to_string(i) + "]", used, first);
  } else if (!path.empty() && !covered(used, path)) {
    *first = path;
  }
}

template <class T>
bool convert_scalar(const YAML::Node& n, T* out) {
  if (!n.IsScalar()) return false;
  try {
    *out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool is_integer_text(const std::string& s) {
  if (s.empty()) return false;
  std::size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

template <class T>
const char* type_name();
template <> const char* type_name<bool>() { return "bool (true/false)"; }
template <> const char* type_name<int>() { return "integer"; }
template <> const char* type_name<int64_t>() { return "integer"; }
template <> const char* type_name<uint32_t>() { return "non-negative integer"; }
template <> const char* type_name<double>() { return "double"; }
template <> const char* type_name<float>() { return "double"; }
template <> const char* type_name<std::string>() { return "string"; }
template <> const char* type_name<std::vector<double>>() { return "list of doubles"; }
template <> const char* type_name<std::vector<int>>() { return "list of integers"; }
template <> const char* type_name<std::vector<std::string>>() { return "list of strings"; }

template <class T>
bool parse(const YAML::Node& n, T* out) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!n.IsScalar()) return false;
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") { *out = true; return true; }
    if (s == "false" || s == "False" || s == "FALSE") { *out = false; return true; }
    return false;
  } else if constexpr (std::is_integral_v<T>) {
    if (!n.IsScalar() || !is_integer_text(n.Scalar())) return false;
    if constexpr (std::is_unsigned_v<T>) {
      if (n.Scalar()[0] == '-') return false;
    }
    return convert_scalar(n, out);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!convert_scalar(n, out)) return false;
    return std::isfinite(*out);
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!n.IsScalar()) return false;
    *out = n.Scalar();
    return true;
  } else {
    if (!n.IsSequence()) return false;
    out->clear();
    for (const auto& e : n) {
      typename T::value_type v;
      if (!parse(e, &v)) return false;
      out->push_back(v);
    }
    return true;
  }
}

// Walks a dotted path without modifying the document (yaml-cpp's non-const operator[]
// inserts, and Node assignment writes through), returning an undefined node when absent.
YAML::Node walk(const YAML::Node& start, const std::vector<std::string>& parts, std::size_t count) {
  YAML::Node cur;
  cur.reset(start);
  for (std::size_t i = 0; i < count; ++i) {
    const YAML::Node& c = cur;
    if (!c.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node next = c[parts[i]];
    if (!next.IsDefined()) return next;
    cur.reset(next);
  }
  return cur;
}

}  // namespace

Config::Config(std::shared_ptr<Document> doc, std::shared_ptr<Node> node, std::string prefix)
    : doc_(std::move(doc)), node_(std::move(node)), prefix_(std::move(prefix)) {}

Config Config::from_file(const std::string& path) {
  auto doc = std::make_shared<Document>();
  doc->source = path;
  try {
    doc->root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot read the file (missing or unreadable)");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ": not valid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (doc->root.IsNull()) doc->root = YAML::Node(YAML::NodeType::Map);
  if (!doc->root.IsMap()) throw ConfigError(path + ": expected a map of keys at the top level");
  return Config(doc, std::make_shared<Node>(Node{doc->root}), "");
}

Config Config::from_string(const std::string& yaml, const std::string& source_name) {
  auto doc = std::make_shared<Document>();
  doc->source = source_name;
  try {
    doc->root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source_name + ": not valid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (doc->root.IsNull()) doc->root = YAML::Node(YAML::NodeType::Map);
  if (!doc->root.IsMap()) throw ConfigError(source_name + ": expected a map of keys at the top level");
  return Config(doc, std::make_shared<Node>(Node{doc->root}), "");
}

void Config::apply_override(const std::string& key_equals_value) {
  auto eq = key_equals_value.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + key_equals_value + ": expected key=value");
  std::string key = key_equals_value.substr(0, eq);
  std::string value = key_equals_value.substr(eq + 1);
  auto parts = split_dots(key);
  YAML::Node n = walk(node_->yaml, parts, parts.size() - 1);
  if (!n.IsDefined() || !n.IsMap() || !walk(n, {parts.back()}, 1).IsDefined())
    throw ConfigError("--set " + key + ": unknown key (not in " + doc_->source + ")");
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::ParserException&) {
    throw ConfigError("--set " + key + ": value '" + value + "' is not valid YAML");
  }
  n[parts.back()] = parsed;
}

std::shared_ptr<Config::Node> Config::lookup(const std::string& key, const char* expected) const {
  auto parts = split_dots(key);
  YAML::Node n = walk(node_->yaml, parts, parts.size());
  if (!n.IsDefined()) {
    throw ConfigError(doc_->source + ": missing key '" + path(key) + "' (expected " + expected + ")");
  }
  return std::make_shared<Node>(Node{n});
}

template <class T>
T Config::get(const std::string& key) const {
  auto n = lookup(key, type_name<T>());
  T value{};
  if (!parse(n->yaml, &value)) {
    fail(key, std::string("expected ") + type_name<T>() + ", got " + describe(n->yaml));
  }
  doc_->used.insert(path(key));
  return value;
}

template bool Config::get<bool>(const std::string&) const;
template int Config::get<int>(const std::string&) const;
template int64_t Config::get<int64_t>(const std::string&) const;
template uint32_t Config::get<uint32_t>(const std::string&) const;
template double Config::get<double>(const std::string&) const;
template float Config::get<float>(const std::string&) const;
template std::string Config::get<std::string>(const std::string&) const;
template std::vector<double> Config::get<std::vector<double>>(const std::string&) const;
template std::vector<int> Config::get<std::vector<int>>(const std::string&) const;
template std::vector<std::string> Config::get<std::vector<std::string>>(const std::string&) const;

double Config::get_double(const std::string& key, double min, double max) const {
  double v = get<double>(key);
  if (v < min || v > max) {
    std::ostringstream os;
    os << "expected a double in [" << min << ", " << max << "], got " << v;
    fail(key, os.str());
  }
  return v;
}

int Config::get_int(const std::string& key, int min, int max) const {
  int v = get<int>(key);
  if (v < min || v > max) {
    fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                  std::to_string(v));
  }
  return v;
}

std::vector<double> Config::get_doubles(const std::string& key, std::size_t n) const {
  auto v = get<std::vector<double>>(key);
  if (v.size() != n) {
    fail(key, "expected a list of " + std::to_string(n) + " doubles, got " + std::to_string(v.size()));
  }
  return v;
}

std::string Config::get_choice(const std::string& key, const std::vector<std::string>& allowed) const {
  auto v = get<std::string>(key);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "expected one of " + list + ", got '" + v + "'");
}

bool Config::has(const std::string& key) const {
  auto parts = split_dots(key);
  return walk(node_->yaml, parts, parts.size()).IsDefined();
}

Config Config::child(const std::string& key) const {
  auto n = lookup(key, "a map");
  if (!n->yaml.IsMap()) fail(key, "expected a map, got " + describe(n->yaml));
  if (n->yaml.size() == 0) doc_->used.insert(path(key));
  return Config(doc_, n, path(key));
}

std::vector<Config> Config::list(const std::string& key) const {
  auto n = lookup(key, "a list of maps");
  if (!n->yaml.IsSequence()) fail(key, "expected a list, got " + describe(n->yaml));
  std::vector<Config> out;
  if (n->yaml.size() == 0) doc_->used.insert(path(key));  // an empty list is a valid answer
  for (std::size_t i = 0; i < n->yaml.size(); ++i) {
    std::string p = path(key) + "[" + std::to_string(i) + "]";
    if (!n->yaml[i].IsMap()) {
      throw ConfigError(doc_->source + ": key '" + p + "': expected a map, got " + describe(n->yaml[i]));
    }
    out.push_back(Config(doc_, std::make_shared<Node>(Node{n->yaml[i]}), p));
  }
  return out;
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_->yaml) out.push_back(kv.first.Scalar());
  return out;
}

void Config::mark_used(const std::string& key) const { doc_->used.insert(path(key)); }

void Config::finish() const {
  std::string first;
  find_unused(node_->yaml, prefix_, doc_->used, &first);
  if (!first.empty()) throw ConfigError(doc_->source + ": unknown key '" + first + "'");
}

const std::string& Config::source() const { return doc_->source; }

std::string Config::path(const std::string& key) const { return join(prefix_, key); }

void Config::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(doc_->source + ": key '" + path(key) + "': " + what);
}

}  // namespace kestrel
