// JSON for every file Kestrel writes or reads: flight reports, benchmark results, test
// fixtures. One library (nlohmann-json, Debian's nlohmann-json3-dev) escapes every string and
// parses every file; nothing writes JSON by hand.
//
// Only the .cpp files that write or read JSON include this header: it brings in nlohmann's,
// which is large. The headers those files expose name Kestrel's own structs.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

#include "kestrel/common/stats.hpp"

namespace kestrel::json {

// Keys stay in the order they are added: a person reads a report top-down, and a committed
// results file diffs line by line between runs.
using Json = nlohmann::ordered_json;

// v rounded to `decimals` places, as printf's %.Nf shows it, so a file holds the figures a
// person reads (0.114, not 0.11423871...): nlohmann writes the shortest text that reads back as
// the same double. NaN and the infinities pass through; nlohmann writes them as null (JSON has
// neither), and every reader takes null for a figure that was not finite (number_at below).
double rounded(double v, int decimals);
// v to `digits` significant digits, as printf's %.Ng (and an ostream's default of 6) shows it.
double significant(double v, int digits);

// {"p50", "p99", "max", "mean", <count_key>}, the figures rounded to `decimals`.
Json percentiles(const Percentiles& p, int decimals, const std::string& count_key = "count");

// The text of a JSON file: indented by `indent` (-1: one line, no spaces), one final newline.
// Bytes that are not UTF-8 (a path or an OS message in an error string) are written as U+FFFD
// instead of making the whole file fail to write.
std::string to_text(const Json& j, int indent = 2);

// Parses `text`; a syntax error throws std::runtime_error naming `where` and the byte offset.
Json parse(const std::string& text, const std::string& where);
// Reads and parses the file at `path`; a missing file or a syntax error throws naming it.
Json read_file(const std::string& path);

// The value at a JSON pointer ("/flight/collisions") as T; throws std::runtime_error naming
// the pointer when it is absent or of another type.
template <class T>
T at(const Json& j, const std::string& pointer) {
  const Json::json_pointer p(pointer);
  if (!j.contains(p)) throw std::runtime_error(pointer + ": missing");
  try {
    return j.at(p).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(pointer + ": " + e.what());
  }
}
// A figure at `pointer`: null (how a NaN or infinity was written) gives `if_null`.
double number_at(const Json& j, const std::string& pointer, double if_null);

}  // namespace kestrel::json
