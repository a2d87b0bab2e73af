// Exact conversions between decimal seconds as datasets write them ("1305031102.160407" in
// TUM's depth.txt) and integer nanoseconds, without going through a double: a double holds
// only ~16 significant digits, so 1305031102.160407 s would come back a few hundred ns off.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace kestrel::capture {

// "123", "123.", "123.4567", ".5": digits with at most one '.', no sign, no exponent, at most
// 11 integer digits (year 5138). Fractions finer than 1 ns are rounded half up.
// Returns nullopt for anything else.
std::optional<int64_t> parse_decimal_seconds_ns(std::string_view text);

// ns >= 0 as seconds with `decimals` (0..9) fraction digits, truncated: 1305031102160407000,
// 6 -> "1305031102.160407".
std::string format_decimal_seconds(int64_t ns, int decimals);

}  // namespace kestrel::capture
