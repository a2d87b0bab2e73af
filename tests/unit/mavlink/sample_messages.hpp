// Shared by the MAVLink tests and the interop tool: the list of message types, messages filled
// with non-trivial seeded values, and a visitor that prints a message's fields for comparison.
#pragma once

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <tuple>
#include <type_traits>

#include "kestrel/mavlink/messages.hpp"

namespace kestrel::mavlink::testing {

using AllMessages = std::tuple<Heartbeat, SysStatus, SetMode, AttitudeQuaternion, LocalPositionNed, CommandLong,
                               CommandAck, SetPositionTargetLocalNed, PositionTargetLocalNed, Timesync,
                               ExtendedSysState, Statustext, Odometry>;

// Calls f(M{}) for every message type M.
template <class F>
void for_each_message_type(F&& f) {
  std::apply([&](auto... m) { (f(m), ...); }, AllMessages{});
}

// Sets every field to a seeded non-zero value (floats in [-1000, 1000], text printable ASCII
// with a quote and a backslash, all 50 bytes used), so no byte of a payload is trivially zero.
struct Filler {
  std::mt19937_64 rng;
  explicit Filler(std::uint64_t seed) : rng(seed) {}

  template <class T>
  void value(T& field) {
    if constexpr (std::is_same_v<T, char>) {
      static const char kChars[] = "Kestrel flies among people \"ok\" \\ 0123456789";
      field = kChars[rng() % (sizeof kChars - 1)];
    } else if constexpr (std::is_floating_point_v<T>) {
      std::uniform_real_distribution<T> d(-1000, 1000);
      do field = d(rng); while (field == 0);
    } else {
      do field = static_cast<T>(rng()); while (field == 0);
    }
  }
  template <class T>
  void operator()(const char*, T& field) {
    value(field);
  }
  template <class T, std::size_t N>
  void operator()(const char*, std::array<T, N>& field) {
    for (T& x : field) value(x);
  }
};

template <class M>
M filled(std::uint64_t seed) {
  M m;
  Filler f(seed);
  M::visit(m, f);
  return m;
}

// "name=value;" for each field in wire order; floats as their bit patterns (NaN-safe, exact).
struct Printer {
  std::string out;
  template <class T>
  void value(const T& x) {
    char text[64];
    if constexpr (std::is_same_v<T, float>) {
      std::uint32_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      std::snprintf(text, sizeof text, "f%08" PRIx32, bits);
    } else if constexpr (std::is_same_v<T, double>) {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      std::snprintf(text, sizeof text, "d%016" PRIx64, bits);
    } else if constexpr (std::is_signed_v<T>) {
      std::snprintf(text, sizeof text, "%lld", static_cast<long long>(x));
    } else {
      std::snprintf(text, sizeof text, "%llu", static_cast<unsigned long long>(x));
    }
    out += text;
  }
  template <class T>
  void operator()(const char* name, const T& field) {
    out += name;
    out += '=';
    value(field);
    out += ';';
  }
  template <class T, std::size_t N>
  void operator()(const char* name, const std::array<T, N>& field) {
    out += name;
    out += "=[";
    for (const T& x : field) {
      value(x);
      out += ',';
    }
    out += "];";
  }
};

template <class M>
std::string fields_text(const M& m) {
  Printer p;
  M::visit(m, p);
  return p.out;
}

}  // namespace kestrel::mavlink::testing
