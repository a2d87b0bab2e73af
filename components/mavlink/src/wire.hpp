// Little-endian field (de)serialisation for the messages' visit(): one writer and one reader
// for every MAVLink field type, so each message's layout is written once (its visit()).
// Explicit byte shifts, not memcpy of structs: correct on any host byte order, no padding.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace kestrel::mavlink::wire {

template <class T>
void put(std::uint8_t*& p, T value) {
  if constexpr (std::is_same_v<T, float>) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    put(p, bits);
  } else if constexpr (std::is_same_v<T, double>) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    put(p, bits);
  } else {
    static_assert(std::is_integral_v<T>, "MAVLink fields are integers, floats, doubles or arrays of them");
    using U = std::make_unsigned_t<T>;
    const U u = static_cast<U>(value);
    for (std::size_t i = 0; i < sizeof(T); ++i) *p++ = static_cast<std::uint8_t>((u >> (8 * i)) & 0xFF);
  }
}

template <class T>
T get(const std::uint8_t*& p) {
  if constexpr (std::is_same_v<T, float>) {
    const auto bits = get<std::uint32_t>(p);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  } else if constexpr (std::is_same_v<T, double>) {
    const auto bits = get<std::uint64_t>(p);
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  } else {
    using U = std::make_unsigned_t<T>;
    U u = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) u = static_cast<U>(u | (static_cast<U>(*p++) << (8 * i)));
    return static_cast<T>(u);
  }
}

struct Writer {
  std::uint8_t* p;
  template <class T>
  void operator()(const char*, const T& field) {
    put(p, field);
  }
  template <class T, std::size_t N>
  void operator()(const char*, const std::array<T, N>& field) {
    for (const T& x : field) put(p, x);
  }
};

struct Reader {
  const std::uint8_t* p;
  template <class T>
  void operator()(const char*, T& field) {
    field = get<T>(p);
  }
  template <class T, std::size_t N>
  void operator()(const char*, std::array<T, N>& field) {
    for (T& x : field) x = get<T>(p);
  }
};

}  // namespace kestrel::mavlink::wire
