// The C++ half of the independent check against node-mavlink (driven by interop_test.js).
//
//   kestrel_mavlink_interop write DIR   frames of every message -> DIR/cpp_frames.bin, with the
//                                       field values and the message table in DIR/cpp_expected.json
//   kestrel_mavlink_interop check DIR   decodes DIR/node_frames.bin (written by node-mavlink) and
//                                       compares every field with DIR/node_expected.txt
//
// node_expected.txt, one record per line:
//   frame <msgid> <seq> <sysid> <compid> <payload_length> <version> <signed 0|1>
//   field <name> <value> [<value> ...]    numbers; floats exact (shortest round-trip), "nan"
//   text <name> <hex bytes up to the first NUL>
//   counters <frames_ok> <frames_v1> <unsupported_signed>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "kestrel/common/json.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "sample_messages.hpp"

namespace km = kestrel::mavlink;

namespace {

using kestrel::json::Json;

// "name": value pairs of a message. Floats and doubles as numbers that read back exactly (a
// float widened to double: Math.fround gives it back), NaN as the string "NaN"; 64-bit integers
// as decimal strings (JSON numbers are doubles); char arrays as the text before the first NUL.
struct JsonFields {
  Json out = Json::object();
  template <class T>
  static Json value(const T& x) {
    if constexpr (std::is_floating_point_v<T>) {
      if (std::isnan(x)) return "NaN";
      return static_cast<double>(x);
    } else if constexpr (sizeof(T) == 8) {
      return std::to_string(x);
    } else {
      return static_cast<long long>(x);
    }
  }
  template <class T>
  void operator()(const char* name, const T& x) {
    out[name] = value(x);
  }
  template <class T, std::size_t N>
  void operator()(const char* name, const std::array<T, N>& a) {
    if constexpr (std::is_same_v<T, char>) {
      std::string s;
      for (char c : a) {
        if (c == '\0') break;
        s += c;
      }
      out[name] = s;
    } else {
      Json values = Json::array();
      for (const T& x : a) values.push_back(value(x));
      out[name] = std::move(values);
    }
  }
};

// Zeroes every field at or after a payload offset (the extension fields from kBaseLength on).
struct ZeroFrom {
  std::size_t from;
  std::size_t offset = 0;
  template <class T>
  void operator()(const char*, T& x) {
    if (offset >= from) x = T{};
    offset += sizeof(T);
  }
  template <class T, std::size_t N>
  void operator()(const char*, std::array<T, N>& a) {
    for (T& x : a) (*this)("", x);
  }
};

int write(const std::string& dir) {
  std::ofstream bin(dir + "/cpp_frames.bin", std::ios::binary);
  Json frames_json = Json::array();
  km::Sender senders[] = {km::Sender(1, 1), km::Sender(42, 191)};
  int n = 0;
  auto emit = [&](auto m) {
    using M = decltype(m);
    km::Sender& sender = senders[n++ % 2];
    const km::EncodedFrame f = sender.encode(m);
    bin.write(reinterpret_cast<const char*>(f.data()), static_cast<std::streamsize>(f.size));
    JsonFields fields;
    M::visit(m, fields);
    frames_json.push_back({{"name", M::kName},
                           {"id", M::kMessageId},
                           {"seq", f.bytes[4]},
                           {"sysid", f.bytes[5]},
                           {"compid", f.bytes[6]},
                           {"payload_length", f.bytes[1]},
                           {"size", f.size},
                           {"fields", std::move(fields.out)}});
  };
  km::testing::for_each_message_type([&](auto m0) {
    using M = decltype(m0);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) emit(km::testing::filled<M>(seed * 7919 + M::kMessageId));
    if (M::kLength > M::kBaseLength) {  // extensions left at zero: the payload travels truncated
      M m = km::testing::filled<M>(M::kMessageId);
      ZeroFrom zero{M::kBaseLength};
      M::visit(m, zero);
      emit(m);
    }
    M zero_message = km::testing::filled<M>(1);
    ZeroFrom all{0};
    M::visit(zero_message, all);
    emit(zero_message);  // all zero: one payload byte on the wire
  });
  km::SetPositionTargetLocalNed nan_yaw = km::testing::filled<km::SetPositionTargetLocalNed>(5);
  nan_yaw.yaw = std::nanf("");
  emit(nan_yaw);

  Json messages_json = Json::array();
  for (const km::MessageInfo* i = km::known_messages_begin(); i != km::known_messages_end(); ++i) {
    messages_json.push_back({{"name", i->name},
                             {"id", i->id},
                             {"crc_extra", i->crc_extra},
                             {"base_length", i->base_length},
                             {"length", i->length}});
  }
  std::ofstream json(dir + "/cpp_expected.json");
  json << kestrel::json::to_text({{"messages", std::move(messages_json)}, {"frames", std::move(frames_json)}});
  std::cout << "wrote " << n << " frames to " << dir << "/cpp_frames.bin\n";
  return bin && json ? 0 : 1;
}

// Compares a decoded message with the expected tokens of its fields, by name.
struct Comparer {
  const std::map<std::string, std::vector<std::string>>& expected;
  std::vector<std::string>& errors;
  std::size_t seen = 0;

  template <class T>
  void check(const std::string& name, const T& actual, const std::string& token) {
    bool ok;
    if constexpr (std::is_floating_point_v<T>) {
      ok = token == "nan" ? std::isnan(actual) : static_cast<T>(std::strtod(token.c_str(), nullptr)) == actual;
    } else if constexpr (std::is_signed_v<T>) {
      ok = std::strtoll(token.c_str(), nullptr, 10) == static_cast<long long>(actual);
    } else {
      ok = std::strtoull(token.c_str(), nullptr, 10) == static_cast<unsigned long long>(actual);
    }
    if (!ok) {
      std::ostringstream s;
      s << name << ": node wrote " << token << ", C++ decoded " << JsonFields::value(actual).dump();
      errors.push_back(s.str());
    }
  }
  const std::vector<std::string>* tokens(const char* name) {
    const auto it = expected.find(name);
    if (it == expected.end()) {
      errors.push_back(std::string("no expected value for field ") + name);
      return nullptr;
    }
    ++seen;
    return &it->second;
  }
  template <class T>
  void operator()(const char* name, const T& actual) {
    const auto* t = tokens(name);
    if (t == nullptr) return;
    if (t->size() != 1) {
      errors.push_back(std::string(name) + ": expected one value");
      return;
    }
    check(name, actual, (*t)[0]);
  }
  template <class T, std::size_t N>
  void operator()(const char* name, const std::array<T, N>& actual) {
    const auto* t = tokens(name);
    if (t == nullptr) return;
    if constexpr (std::is_same_v<T, char>) {
      std::string hex;
      for (char c : actual) {
        if (c == '\0') break;
        char h[3];
        std::snprintf(h, sizeof h, "%02x", static_cast<unsigned char>(c));
        hex += h;
      }
      const std::string want = t->empty() ? "" : (*t)[0];
      if (hex != want) errors.push_back(std::string(name) + ": node wrote " + want + ", C++ decoded " + hex);
    } else {
      if (t->size() != N) {
        errors.push_back(std::string(name) + ": expected " + std::to_string(N) + " values");
        return;
      }
      for (std::size_t i = 0; i < N; ++i) check(std::string(name) + "[" + std::to_string(i) + "]", actual[i], (*t)[i]);
    }
  }
};

struct ExpectedFrame {
  std::uint32_t msgid = 0;
  int seq = 0, sysid = 0, compid = 0, payload_length = 0, version = 0;
  bool is_signed = false;
  std::map<std::string, std::vector<std::string>> fields;
};

int check(const std::string& dir) {
  std::ifstream bin(dir + "/node_frames.bin", std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(bin)), std::istreambuf_iterator<char>());
  std::ifstream text(dir + "/node_expected.txt");
  if (!bin || bytes.empty() || !text) {
    std::cerr << "cannot read " << dir << "/node_frames.bin or node_expected.txt\n";
    return 1;
  }
  std::vector<ExpectedFrame> expected;
  std::uint64_t want_ok = 0, want_v1 = 0, want_signed = 0;
  std::string line;
  while (std::getline(text, line)) {
    std::istringstream in(line);
    std::string kind, name, token;
    in >> kind;
    if (kind == "frame") {
      ExpectedFrame f;
      int s = 0;
      in >> f.msgid >> f.seq >> f.sysid >> f.compid >> f.payload_length >> f.version >> s;
      f.is_signed = s != 0;
      expected.push_back(f);
    } else if (kind == "field" || kind == "text") {
      in >> name;
      auto& tokens = expected.back().fields[name];
      while (in >> token) tokens.push_back(token);
    } else if (kind == "counters") {
      in >> want_ok >> want_v1 >> want_signed;
    }
  }

  km::Parser parser;
  // In 5-byte pieces, as a serial port might deliver them.
  for (std::size_t i = 0; i < bytes.size(); i += 5) parser.push(bytes.data() + i, std::min<std::size_t>(5, bytes.size() - i));
  std::vector<km::Frame> frames;
  km::Frame frame;
  while (parser.next(frame)) frames.push_back(frame);

  std::vector<std::string> errors;
  std::size_t next = 0, fields_checked = 0;
  for (const ExpectedFrame& want : expected) {
    if (want.is_signed) continue;  // must have been skipped: counted below
    const std::string where = "frame " + std::to_string(next) + " (id " + std::to_string(want.msgid) + ")";
    if (next >= frames.size()) {
      errors.push_back(where + ": not decoded");
      break;
    }
    const km::Frame& got = frames[next];
    if (got.message_id != want.msgid || got.sequence != want.seq) {
      errors.push_back(where + " seq " + std::to_string(want.seq) + ": not decoded");
      continue;  // the frame decoded next belongs to a later expectation
    }
    ++next;
    if (got.system_id != want.sysid || got.component_id != want.compid || got.payload_length != want.payload_length ||
        got.version != want.version) {
      errors.push_back(where + ": header differs (sysid " + std::to_string(got.system_id) + " compid " +
                       std::to_string(got.component_id) + " len " + std::to_string(got.payload_length) + " v" +
                       std::to_string(got.version) + ")");
      continue;
    }
    std::vector<std::string> field_errors;
    Comparer compare{want.fields, field_errors};
    bool known = false;
    km::testing::for_each_message_type([&](auto m0) {
      using M = decltype(m0);
      if (got.message_id != M::kMessageId) return;
      known = true;
      const M decoded = *km::decode<M>(got);
      M::visit(decoded, compare);
    });
    if (!known) field_errors.push_back("no C++ type for this id");
    if (compare.seen != want.fields.size()) field_errors.push_back("node wrote fields C++ does not have");
    fields_checked += compare.seen;
    for (const auto& e : field_errors) errors.push_back(where + ": " + e);
  }
  if (next != frames.size()) errors.push_back("C++ decoded " + std::to_string(frames.size() - next) + " extra frames");
  const auto& c = parser.counters();
  if (c.frames_ok != want_ok || c.frames_v1 != want_v1 || c.unsupported_signed != want_signed || c.bad_crc != 0 ||
      c.bytes_dropped != 0 || c.unknown_message != 0) {
    errors.push_back("parser counters: ok " + std::to_string(c.frames_ok) + " v1 " + std::to_string(c.frames_v1) +
                     " signed " + std::to_string(c.unsupported_signed) + " bad_crc " + std::to_string(c.bad_crc) +
                     " dropped " + std::to_string(c.bytes_dropped) + " unknown " + std::to_string(c.unknown_message) +
                     "; expected ok " + std::to_string(want_ok) + " v1 " + std::to_string(want_v1) + " signed " +
                     std::to_string(want_signed));
  }
  for (std::size_t i = 0; i < errors.size() && i < 30; ++i) std::cerr << "C++ decode of node-mavlink frames: " << errors[i] << "\n";
  std::cout << "C++ decoded " << frames.size() << " node-mavlink frames, " << fields_checked << " fields compared, "
            << errors.size() << " mismatches\n";
  return errors.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc == 3 ? argv[1] : "";
  if (mode == "write") return write(argv[2]);
  if (mode == "check") return check(argv[2]);
  std::cerr << "usage: kestrel_mavlink_interop write|check DIR\n";
  return 2;
}
