// One declaration per parameter (DESIGN.md §5): every component lists its keys once, in a
// function that names each key with its unit, range and meaning and binds it to the field it
// fills; the field's initializer in the C++ struct is its default. The same function
//   - loads a parameter file (ParameterDeclarations::loading): each key read, type- and
//     range-checked with the file and key named on error, rules across keys checked, derived
//     values computed;
//   - describes the parameters (ParameterDeclarations::describing): the shipped YAML file and the
//     README's parameter table are rendered from that description (parameter_docs.hpp), and a CI
//     test fails when either differs from what the code declares.
//
//   void declare(ParameterDeclarations& d, MapServerConfig& c) {
//     d.section("grid", "the planner's local grid");
//     d.number("grid.resolution_m", &c.grid.resolution_m, {0.02, 1.0}, "m", "voxel edge");
//     d.rule("grid.size_m", [&] { return c.grid.size_m > 2 * c.grid.resolution_m; }, "must span several voxels");
//     d.derive([&] { c.inflation_voxels = ...; });
//   }
//
// Ranges are closed ([min, max]); messages are Config's (config.hpp). Not thread safe; use at
// start-up.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "kestrel/common/config.hpp"

namespace kestrel {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  // "[0.1, 20]", "≥ 0", "" (any)
  std::string text() const;
};

// One row of the documentation, in declaration order: a section (a group of keys with a comment)
// or a parameter.
struct ParameterDoc {
  bool is_section = false;
  std::string key;           // dotted path ("search.horizon_m"); a section's prefix ("search")
  std::string type;          // "number", "integer", "boolean", "text", "one of …", "list of 3 numbers", …
  std::string unit;          // "m/s", "deg", "" (none)
  std::string default_yaml;  // the default as YAML text ("2.5", "[0.4, 0.8]", "perception")
  std::string range;         // Range::text(), or the allowed words
  std::string meaning;       // a section's comment, or the parameter's meaning
};

struct RuleDoc {
  std::string key;   // the key an error names
  std::string text;  // what must hold ("must be below limits.max_altitude_m")
};

struct ParameterDocs {
  std::string component;  // "planner"
  std::string title;      // first comment line of the YAML file
  std::vector<std::string> notes;  // further comment lines at the top of the file
  std::vector<ParameterDoc> entries;
  std::vector<RuleDoc> rules;
};

class ParameterDeclarations {
 public:
  // Reads every declared key from `config` into the bound fields. Call finish() after the
  // declaration function: it checks the rules and computes the derived values.
  static ParameterDeclarations loading(const Config& config);
  // Records the declarations; fields keep their values (a default-constructed struct's are the
  // defaults). finish() computes the derived values, so the struct then holds the full defaults.
  static ParameterDeclarations describing(std::string component);

  // The YAML file's header comment (describing only; ignored when loading).
  void title(std::string first_line, std::vector<std::string> notes = {});
  void section(std::string prefix, std::string comment);

  void number(const std::string& key, double* field, Range range, std::string unit, std::string meaning);
  void number(const std::string& key, float* field, Range range, std::string unit, std::string meaning);
  // The file holds field / scale (e.g. degrees for a field in radians: scale = π / 180). The
  // default is written to 15 significant digits, so 60 degrees stays 60.0 although
  // (60 * π / 180) / (π / 180) is 59.999999999999993 in doubles.
  void scaled_number(const std::string& key, double* field, double scale, Range range, std::string unit,
                     std::string meaning);
  void integer(const std::string& key, int* field, Range range, std::string unit, std::string meaning);
  // Integers stored in narrower, wider or unsigned fields (ports, MAVLink ids, counts, 32-bit
  // seeds); a value the field's type cannot hold is refused like one outside the range.
  template <class Int>
  void integer_as(const std::string& key, Int* field, Range range, std::string unit, std::string meaning);
  void flag(const std::string& key, bool* field, std::string meaning);
  void text(const std::string& key, std::string* field, std::string meaning);
  // One of the words; the field is the word itself.
  void choice(const std::string& key, std::string* field, std::vector<std::string> allowed, std::string meaning);
  // One of the words, each standing for an enumerator.
  template <class Enum>
  void choice(const std::string& key, Enum* field, std::vector<std::pair<std::string, Enum>> words,
              std::string meaning);
  // count 0: any length (at least min_count); otherwise exactly count numbers, each within range.
  void numbers(const std::string& key, std::vector<double>* field, std::size_t count, Range each, std::string unit,
               std::string meaning, std::size_t min_count = 0);
  // Exactly field->size() numbers in a fixed-size field that is not a std::vector
  // (std::array<double, N>, Eigen::Vector3d: anything with size() and operator[]).
  template <class Fixed>
  void numbers_as(const std::string& key, Fixed* field, Range each, std::string unit, std::string meaning);
  void words(const std::string& key, std::vector<std::string>* field, std::string meaning);

  // A condition across keys, checked by finish() once every key is read and every derived value
  // computed; when it does not hold, start-up stops with "<file>: key '<key>': <text>".
  void rule(const std::string& key, std::function<bool()> holds, std::string text);
  // Values computed from several keys, set by finish() (after loading, or on the defaults).
  void derive(std::function<void()> compute);

  // Loading: derived values, then rules. Describing: derived values. Returns the docs.
  const ParameterDocs& finish();

  bool is_loading() const { return config_.has_value(); }
  const ParameterDocs& docs() const { return docs_; }

 private:
  ParameterDeclarations() = default;
  void describe(const std::string& key, std::string type, std::string unit, std::string default_yaml,
                std::string range, std::string meaning);
  // The value within range and within [type_min, type_max] (the field's type).
  long long read_integer(const std::string& key, Range range, long long type_min, long long type_max) const;
  std::string read_choice(const std::string& key, const std::vector<std::string>& allowed) const;
  [[noreturn]] static void throw_no_word_for_default(const std::string& key);

  std::optional<Config> config_;
  ParameterDocs docs_;
  std::vector<std::function<void()>> derived_;
  std::vector<std::pair<RuleDoc, std::function<bool()>>> rules_;
};

// A component's declaration function, void declare(ParameterDeclarations&, Struct&), used the
// three ways a component needs it: to load a file (every key read and checked, rules, derived
// values; Config::finish() is the caller's), for the declared defaults (with their derived
// values), and for the docs (`--print-params`).
template <class Struct, class Declare>
Struct load_declared(const Config& config, Declare declare) {
  Struct s;
  ParameterDeclarations d = ParameterDeclarations::loading(config);
  declare(d, s);
  d.finish();
  return s;
}

// Describes a default-constructed *s (left holding the defaults with their derived values).
template <class Struct, class Declare>
ParameterDocs describe_declared(std::string component, Declare declare, Struct* s) {
  ParameterDeclarations d = ParameterDeclarations::describing(std::move(component));
  declare(d, *s);
  return d.finish();
}

template <class Struct, class Declare>
Struct declared_defaults(std::string component, Declare declare) {
  Struct s;
  describe_declared(std::move(component), declare, &s);
  return s;
}

template <class Struct, class Declare>
ParameterDocs declared_docs(std::string component, Declare declare) {
  Struct s;
  return describe_declared(std::move(component), declare, &s);
}

// YAML text of a default value, as the shipped file writes it.
std::string yaml_value(double v);
std::string yaml_value(const std::string& s);
std::string yaml_value(const std::vector<double>& v);
std::string yaml_value(const std::vector<std::string>& v);

template <class Int>
void ParameterDeclarations::integer_as(const std::string& key, Int* field, Range range, std::string unit,
                                       std::string meaning) {
  if (is_loading()) {
    using Limits = std::numeric_limits<Int>;
    constexpr long long kLongMax = std::numeric_limits<long long>::max();
    constexpr long long type_min = std::is_signed_v<Int> ? static_cast<long long>(Limits::min()) : 0;
    constexpr bool wider_than_long =
        static_cast<unsigned long long>(Limits::max()) > static_cast<unsigned long long>(kLongMax);
    constexpr long long type_max = wider_than_long ? kLongMax : static_cast<long long>(Limits::max());
    *field = static_cast<Int>(read_integer(key, range, type_min, type_max));
    return;
  }
  describe(key, "integer", std::move(unit), std::to_string(static_cast<long long>(*field)), range.text(),
           std::move(meaning));
}

template <class Fixed>
void ParameterDeclarations::numbers_as(const std::string& key, Fixed* field, Range each, std::string unit,
                                       std::string meaning) {
  const auto n = static_cast<std::size_t>(field->size());
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = (*field)[i];
  numbers(key, &v, n, each, std::move(unit), std::move(meaning));
  for (std::size_t i = 0; i < n; ++i) (*field)[i] = v[i];  // loading: the numbers read; describing: unchanged
}

template <class Enum>
void ParameterDeclarations::choice(const std::string& key, Enum* field, std::vector<std::pair<std::string, Enum>> words,
                                   std::string meaning) {
  std::vector<std::string> allowed;
  for (const auto& w : words) allowed.push_back(w.first);
  if (is_loading()) {
    const std::string word = read_choice(key, allowed);
    for (const auto& w : words)
      if (w.first == word) *field = w.second;
    return;
  }
  std::string current;
  for (const auto& w : words)
    if (w.second == *field) current = w.first;
  if (current.empty()) throw_no_word_for_default(key);
  std::string range;
  for (const auto& a : allowed) range += (range.empty() ? "" : ", ") + a;
  describe(key, "one of", "", current, range, std::move(meaning));
}

}  // namespace kestrel
