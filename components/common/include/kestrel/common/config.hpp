// Strict parameters from YAML (DESIGN.md §5).
//
// Every key a component reads must be present and of the expected type, and every key in
// the file must be read by someone: finish() names the first key nobody asked for, so a
// misspelt key stops start-up instead of silently falling back to a default. Every error is
// one line naming the file, the key and what was expected:
//   config/perception.yaml: key 'cluster.eps_m': expected double, got 'abc'
//
// Keys are dotted paths into nested maps ("cluster.eps_m"); list elements are written
// "obstacles[2].size". A Config is a cheap view: child() and list() share the parent's
// document and its record of keys read. Not thread safe; read it at start-up.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace kestrel {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Config {
 public:
  // Throws ConfigError when the file is missing or is not valid YAML.
  static Config from_file(const std::string& path);
  // source_name stands in for the file name in messages.
  static Config from_string(const std::string& yaml, const std::string& source_name);

  // "key=value" from --set: the key must already exist in the document; the value is parsed
  // as YAML and replaces it (its type is checked when the key is read).
  void apply_override(const std::string& key_equals_value);

  // T is one of bool, int, int64_t, uint32_t, double, float, std::string,
  // std::vector<double>, std::vector<int>, std::vector<std::string>.
  template <class T>
  T get(const std::string& key) const;

  // A number within [min, max]; out of range is a ConfigError naming both.
  double get_double(const std::string& key, double min = -std::numeric_limits<double>::infinity(),
                    double max = std::numeric_limits<double>::infinity()) const;
  int get_int(const std::string& key, int min = std::numeric_limits<int>::min(),
              int max = std::numeric_limits<int>::max()) const;
  // A list of exactly n numbers.
  std::vector<double> get_doubles(const std::string& key, std::size_t n) const;
  // One of the allowed words.
  std::string get_choice(const std::string& key, const std::vector<std::string>& allowed) const;

  bool has(const std::string& key) const;
  Config child(const std::string& key) const;             // a nested map
  std::vector<Config> list(const std::string& key) const;  // a list of maps
  // The keys of a map (for maps whose keys are names, such as launch processes).
  std::vector<std::string> keys() const;
  // Marks a subtree as read without reading it (for a key whose subtree another parser owns).
  void mark_used(const std::string& key) const;

  // Throws ConfigError naming the first key that was never read.
  void finish() const;

  const std::string& source() const;
  // The full dotted path of key below this view, as messages print it.
  std::string path(const std::string& key) const;
  // Throws ConfigError "<source>: key '<path>': <what>", for checks a component makes itself.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  struct Document;
  struct Node;
  Config(std::shared_ptr<Document> doc, std::shared_ptr<Node> node, std::string prefix);
  std::shared_ptr<Node> lookup(const std::string& key, const char* expected) const;
  std::shared_ptr<Document> doc_;
  std::shared_ptr<Node> node_;
  std::string prefix_;
};

}  // namespace kestrel
