#include "kestrel/common/json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace kestrel::json {

namespace {

// The double that printf's `format` (with `digits`) shows for v: the same figure the hand-written
// writers printed, so results files keep their values.
double as_printed(const char* format, double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, format, digits, v);
  return std::strtod(text, nullptr);
}

}  // namespace

double rounded(double v, int decimals) {
  // Not finite: kept (written as null). At 1e15 and above a double has no decimals to round.
  if (!std::isfinite(v) || std::fabs(v) >= 1e15) return v;
  return as_printed("%.*f", v, std::clamp(decimals, 0, 17));
}

double significant(double v, int digits) {
  if (!std::isfinite(v)) return v;
  return as_printed("%.*g", v, std::clamp(digits, 1, 17));
}

Json percentiles(const Percentiles& p, int decimals, const std::string& count_key) {
  Json j;
  j["p50"] = rounded(p.p50, decimals);
  j["p99"] = rounded(p.p99, decimals);
  j["max"] = rounded(p.max, decimals);
  j["mean"] = rounded(p.mean, decimals);
  j[count_key] = p.count;
  return j;
}

std::string to_text(const Json& j, int indent) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace) + "\n";
}

Json parse(const std::string& text, const std::string& where) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.what() names the line, column and what was expected; e.byte is the offset.
    throw std::runtime_error(where + ": invalid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  }
}

Json read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

double number_at(const Json& j, const std::string& pointer, double if_null) {
  const Json::json_pointer p(pointer);
  if (j.contains(p) && j.at(p).is_null()) return if_null;
  return at<double>(j, pointer);
}

}  // namespace kestrel::json
