#include "kestrel/common/parameters.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace kestrel {
namespace {

std::string number_text(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back as v
  std::string s(buf, r.ptr);
  // A real number keeps a decimal point (YAML reads "1e-05" as text), so the file shows it is one.
  if (s.find('.') == std::string::npos) {
    const std::size_t e = s.find('e');
    if (e == std::string::npos) s += ".0";
    else s.insert(e, ".0");
  }
  return s;
}

// v to 15 significant digits: what a conversion leaves in the last bits of a double goes.
double to_15_digits(double v) {
  if (!std::isfinite(v)) return v;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return std::strtod(buf, nullptr);
}

// Six significant digits: a bound is read by a person (pi shows as 3.14159).
std::string range_bound(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool plain_scalar(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.' || c == '/' || c == '$' || c == '{' || c == '}';
    if (!ok) return false;
  }
  // Words YAML would read as something else stay quoted.
  static const char* kSpecial[] = {"true", "false", "null", "yes", "no", "on", "off", "True", "False", "~"};
  for (const char* w : kSpecial)
    if (s == w) return false;
  const char c0 = s[0];
  return !(c0 == '-' || c0 == '.' || (c0 >= '0' && c0 <= '9') || c0 == '{');
}

}  // namespace

std::string Range::text() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) return "[" + range_bound(min) + ", " + range_bound(max) + "]";
  if (lo) return "≥ " + range_bound(min);
  if (hi) return "≤ " + range_bound(max);
  return "";
}

std::string yaml_value(double v) { return number_text(v); }

std::string yaml_value(const std::string& s) {
  if (plain_scalar(s)) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string yaml_value(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number_text(v[i]);
  return out + "]";
}

std::string yaml_value(const std::vector<std::string>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + yaml_value(v[i]);
  return out + "]";
}

ParameterDeclarations ParameterDeclarations::loading(const Config& config) {
  ParameterDeclarations d;
  d.config_ = config;
  return d;
}

ParameterDeclarations ParameterDeclarations::describing(std::string component) {
  ParameterDeclarations d;
  d.docs_.component = std::move(component);
  return d;
}

void ParameterDeclarations::title(std::string first_line, std::vector<std::string> notes) {
  docs_.title = std::move(first_line);
  docs_.notes = std::move(notes);
}

void ParameterDeclarations::section(std::string prefix, std::string comment) {
  if (is_loading()) return;
  ParameterDoc e;
  e.is_section = true;
  e.key = std::move(prefix);
  e.meaning = std::move(comment);
  docs_.entries.push_back(std::move(e));
}

void ParameterDeclarations::describe(const std::string& key, std::string type, std::string unit,
                                     std::string default_yaml, std::string range, std::string meaning) {
  for (const auto& e : docs_.entries)
    if (!e.is_section && e.key == key) throw std::logic_error("parameter '" + key + "' is declared twice");
  ParameterDoc e;
  e.key = key;
  e.type = std::move(type);
  e.unit = std::move(unit);
  e.default_yaml = std::move(default_yaml);
  e.range = std::move(range);
  e.meaning = std::move(meaning);
  docs_.entries.push_back(std::move(e));
}

void ParameterDeclarations::throw_no_word_for_default(const std::string& key) {
  throw std::logic_error("parameter '" + key + "': the field's default is none of its words");
}

long long ParameterDeclarations::read_integer(const std::string& key, Range range, long long type_min,
                                               long long type_max) const {
  // Bounds beyond what the type holds are the type's (and keep the double -> integer casts defined).
  const double tmin = static_cast<double>(type_min), tmax = static_cast<double>(type_max);
  const long long lo = range.min > tmin ? static_cast<long long>(std::ceil(range.min)) : type_min;
  const long long hi = range.max < tmax ? static_cast<long long>(std::floor(range.max)) : type_max;
  const std::int64_t v = config_->get<std::int64_t>(key);
  if (v < lo || v > hi) {
    config_->fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                           std::to_string(v));
  }
  return v;
}

std::string ParameterDeclarations::read_choice(const std::string& key, const std::vector<std::string>& allowed) const {
  return config_->get_choice(key, allowed);
}

void ParameterDeclarations::number(const std::string& key, double* field, Range range, std::string unit,
                                   std::string meaning) {
  if (is_loading()) {
    *field = config_->get_double(key, range.min, range.max);
    return;
  }
  describe(key, "number", std::move(unit), number_text(*field), range.text(), std::move(meaning));
}

void ParameterDeclarations::number(const std::string& key, float* field, Range range, std::string unit,
                                   std::string meaning) {
  double v = *field;
  number(key, &v, range, std::move(unit), std::move(meaning));
  *field = static_cast<float>(v);
}

void ParameterDeclarations::scaled_number(const std::string& key, double* field, double scale, Range range,
                                          std::string unit, std::string meaning) {
  if (is_loading()) {
    *field = config_->get_double(key, range.min, range.max) * scale;
    return;
  }
  describe(key, "number", std::move(unit), number_text(to_15_digits(*field / scale)), range.text(),
           std::move(meaning));
}

void ParameterDeclarations::integer(const std::string& key, int* field, Range range, std::string unit,
                                    std::string meaning) {
  integer_as(key, field, range, std::move(unit), std::move(meaning));
}

void ParameterDeclarations::flag(const std::string& key, bool* field, std::string meaning) {
  if (is_loading()) {
    *field = config_->get<bool>(key);
    return;
  }
  describe(key, "boolean", "", *field ? "true" : "false", "", std::move(meaning));
}

void ParameterDeclarations::text(const std::string& key, std::string* field, std::string meaning) {
  if (is_loading()) {
    *field = config_->get<std::string>(key);
    return;
  }
  describe(key, "text", "", yaml_value(*field), "", std::move(meaning));
}

void ParameterDeclarations::choice(const std::string& key, std::string* field, std::vector<std::string> allowed,
                                   std::string meaning) {
  if (is_loading()) {
    *field = read_choice(key, allowed);
    return;
  }
  bool known = false;
  std::string range;
  for (const auto& a : allowed) {
    known = known || a == *field;
    range += (range.empty() ? "" : ", ") + a;
  }
  if (!known) throw_no_word_for_default(key);
  describe(key, "one of", "", *field, range, std::move(meaning));
}

void ParameterDeclarations::numbers(const std::string& key, std::vector<double>* field, std::size_t count, Range each,
                                    std::string unit, std::string meaning, std::size_t min_count) {
  if (is_loading()) {
    std::vector<double> v = count > 0 ? config_->get_doubles(key, count) : config_->get<std::vector<double>>(key);
    if (v.size() < min_count)
      config_->fail(key, "needs at least " + std::to_string(min_count) + (min_count == 1 ? " number" : " numbers"));
    for (double x : v)
      if (!(x >= each.min && x <= each.max)) config_->fail(key, "each number must lie in " + each.text());
    *field = std::move(v);
    return;
  }
  const std::string type = count > 0 ? "list of " + std::to_string(count) + " numbers" : "list of numbers";
  const std::string range = each.text().empty() ? "" : "each in " + each.text();
  describe(key, type, std::move(unit), yaml_value(*field), range, std::move(meaning));
}

void ParameterDeclarations::words(const std::string& key, std::vector<std::string>* field, std::string meaning) {
  if (is_loading()) {
    *field = config_->get<std::vector<std::string>>(key);
    return;
  }
  describe(key, "list of words", "", yaml_value(*field), "", std::move(meaning));
}

void ParameterDeclarations::rule(const std::string& key, std::function<bool()> holds, std::string text) {
  RuleDoc r{key, std::move(text)};
  if (!is_loading()) docs_.rules.push_back(r);
  rules_.emplace_back(std::move(r), std::move(holds));
}

void ParameterDeclarations::derive(std::function<void()> compute) { derived_.push_back(std::move(compute)); }

const ParameterDocs& ParameterDeclarations::finish() {
  for (const auto& f : derived_) f();
  if (is_loading()) {
    for (const auto& [doc, holds] : rules_)
      if (!holds()) config_->fail(doc.key, doc.text);
  }
  return docs_;
}

}  // namespace kestrel
