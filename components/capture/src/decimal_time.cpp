#include "kestrel/capture/decimal_time.hpp"

#include <cstdio>
#include <stdexcept>

namespace kestrel::capture {

std::optional<int64_t> parse_decimal_seconds_ns(std::string_view text) {
  if (text.empty()) return std::nullopt;
  int64_t whole = 0;
  int whole_digits = 0;
  std::size_t i = 0;
  for (; i < text.size() && text[i] != '.'; ++i) {
    const char c = text[i];
    if (c < '0' || c > '9') return std::nullopt;
    if (++whole_digits > 11) return std::nullopt;
    whole = whole * 10 + (c - '0');
  }
  int64_t frac_ns = 0;
  int frac_digits = 0;
  bool round_up = false;
  if (i < text.size()) {  // text[i] == '.'
    for (++i; i < text.size(); ++i) {
      const char c = text[i];
      if (c < '0' || c > '9') return std::nullopt;
      if (frac_digits < 9) {
        frac_ns = frac_ns * 10 + (c - '0');
      } else if (frac_digits == 9) {
        round_up = c >= '5';
      }
      ++frac_digits;
    }
  }
  if (whole_digits == 0 && frac_digits == 0) return std::nullopt;  // "." alone
  for (int d = frac_digits; d < 9; ++d) frac_ns *= 10;
  return whole * 1'000'000'000 + frac_ns + (round_up ? 1 : 0);
}

std::string format_decimal_seconds(int64_t ns, int decimals) {
  if (ns < 0 || decimals < 0 || decimals > 9) throw std::invalid_argument("format_decimal_seconds: bad arguments");
  const int64_t whole = ns / 1'000'000'000;
  int64_t frac = ns % 1'000'000'000;
  for (int d = decimals; d < 9; ++d) frac /= 10;
  char buf[48];
  if (decimals == 0) {
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(whole));
  } else {
    std::snprintf(buf, sizeof buf, "%lld.%0*lld", static_cast<long long>(whole), decimals, static_cast<long long>(frac));
  }
  return buf;
}

}  // namespace kestrel::capture
