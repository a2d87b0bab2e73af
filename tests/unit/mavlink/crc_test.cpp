// CRC-16/MCRF4XX against its published check value and a bit-by-bit reference, and every
// message's CRC_EXTRA and wire order derived from its XML definition the way mavgen does it.
#include "kestrel/mavlink/crc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "sample_messages.hpp"

namespace kestrel::mavlink {
namespace {

// The textbook form: reflected polynomial 0x8408, one bit at a time.
std::uint16_t crc_bitwise(const std::vector<std::uint8_t>& data) {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : data) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0x8408) : crc >> 1;
  }
  return crc;
}

TEST(Crc, CheckValueOf123456789) {
  const std::string s = "123456789";
  EXPECT_EQ(crc16_mcrf4xx(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), 0x6F91);
}

TEST(Crc, EmptyInputIsTheInitialValue) { EXPECT_EQ(crc16_mcrf4xx(nullptr, 0), 0xFFFF); }

TEST(Crc, MatchesTheBitwiseReferenceOnRandomData) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> data(rng() % 300);
    for (auto& b : data) b = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(crc16_mcrf4xx(data.data(), data.size()), crc_bitwise(data)) << "length " << data.size();
  }
}

TEST(Crc, ContinuesAcrossChunks) {
  const std::vector<std::uint8_t> data = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::uint16_t first = crc16_mcrf4xx(data.data(), 4);
  EXPECT_EQ(crc16_mcrf4xx(data.data() + 4, 6, first), crc16_mcrf4xx(data.data(), data.size()));
}

// A message as its XML defines it: fields in definition order, extensions after the marker.
struct FieldDef {
  std::string type;  // base type for arrays; "uint8_t_mavlink_version" counts as "uint8_t"
  std::string name;
  int array_length = 0;
};
struct MessageDef {
  std::string name;
  std::vector<FieldDef> fields;      // base fields
  std::vector<FieldDef> extensions;  // never reordered, not part of CRC_EXTRA
};

int type_size(const std::string& t) {
  if (t == "uint64_t" || t == "int64_t" || t == "double") return 8;
  if (t == "uint32_t" || t == "int32_t" || t == "float") return 4;
  if (t == "uint16_t" || t == "int16_t") return 2;
  return 1;
}

// mavgen: base fields stably sorted by element size, largest first.
std::vector<FieldDef> wire_order(const MessageDef& m) {
  std::vector<FieldDef> order = m.fields;
  std::stable_sort(order.begin(), order.end(),
                   [](const FieldDef& a, const FieldDef& b) { return type_size(a.type) > type_size(b.type); });
  order.insert(order.end(), m.extensions.begin(), m.extensions.end());
  return order;
}

// mavgen: CRC over "NAME ", then "type name " per base field in wire order (plus the array
// length byte for arrays), folded to one byte.
std::uint8_t crc_extra(const MessageDef& m) {
  std::uint16_t crc = kCrcInit;
  auto add = [&](const std::string& s) {
    for (char c : s) crc = crc_accumulate(static_cast<std::uint8_t>(c), crc);
  };
  add(m.name + " ");
  std::vector<FieldDef> base = wire_order(m);
  base.resize(m.fields.size());
  for (const auto& f : base) {
    add((f.type == "uint8_t_mavlink_version" ? std::string("uint8_t") : f.type) + " ");
    add(f.name + " ");
    if (f.array_length > 0) crc = crc_accumulate(static_cast<std::uint8_t>(f.array_length), crc);
  }
  return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

int payload_size(const std::vector<FieldDef>& fields) {
  int n = 0;
  for (const auto& f : fields) n += type_size(f.type) * std::max(1, f.array_length);
  return n;
}

std::vector<FieldDef> floats(std::initializer_list<const char*> names) {
  std::vector<FieldDef> v;
  for (const char* n : names) v.push_back({"float", n});
  return v;
}

template <class... Parts>
std::vector<FieldDef> cat(Parts... parts) {
  std::vector<FieldDef> v;
  (v.insert(v.end(), parts.begin(), parts.end()), ...);
  return v;
}

// Transcribed from minimal.xml / common.xml in definition (not wire) order.
std::vector<MessageDef> definitions() {
  using F = std::vector<FieldDef>;
  const F target_xyz = floats({"x", "y", "z", "vx", "vy", "vz", "afx", "afy", "afz", "yaw", "yaw_rate"});
  return {
      {"HEARTBEAT",
       {{"uint8_t", "type"}, {"uint8_t", "autopilot"}, {"uint8_t", "base_mode"}, {"uint32_t", "custom_mode"},
        {"uint8_t", "system_status"}, {"uint8_t_mavlink_version", "mavlink_version"}},
       {}},
      {"SYS_STATUS",
       {{"uint32_t", "onboard_control_sensors_present"}, {"uint32_t", "onboard_control_sensors_enabled"},
        {"uint32_t", "onboard_control_sensors_health"}, {"uint16_t", "load"}, {"uint16_t", "voltage_battery"},
        {"int16_t", "current_battery"}, {"int8_t", "battery_remaining"}, {"uint16_t", "drop_rate_comm"},
        {"uint16_t", "errors_comm"}, {"uint16_t", "errors_count1"}, {"uint16_t", "errors_count2"},
        {"uint16_t", "errors_count3"}, {"uint16_t", "errors_count4"}},
       {{"uint32_t", "onboard_control_sensors_present_extended"},
        {"uint32_t", "onboard_control_sensors_enabled_extended"},
        {"uint32_t", "onboard_control_sensors_health_extended"}}},
      {"SET_MODE", {{"uint8_t", "target_system"}, {"uint8_t", "base_mode"}, {"uint32_t", "custom_mode"}}, {}},
      {"ATTITUDE_QUATERNION",
       cat(F{{"uint32_t", "time_boot_ms"}}, floats({"q1", "q2", "q3", "q4", "rollspeed", "pitchspeed", "yawspeed"})),
       {{"float", "repr_offset_q", 4}}},
      {"LOCAL_POSITION_NED", cat(F{{"uint32_t", "time_boot_ms"}}, floats({"x", "y", "z", "vx", "vy", "vz"})), {}},
      {"COMMAND_LONG",
       cat(F{{"uint8_t", "target_system"}, {"uint8_t", "target_component"}, {"uint16_t", "command"},
             {"uint8_t", "confirmation"}},
           floats({"param1", "param2", "param3", "param4", "param5", "param6", "param7"})),
       {}},
      {"COMMAND_ACK",
       {{"uint16_t", "command"}, {"uint8_t", "result"}},
       {{"uint8_t", "progress"}, {"int32_t", "result_param2"}, {"uint8_t", "target_system"},
        {"uint8_t", "target_component"}}},
      {"SET_POSITION_TARGET_LOCAL_NED",
       cat(F{{"uint32_t", "time_boot_ms"}, {"uint8_t", "target_system"}, {"uint8_t", "target_component"},
             {"uint8_t", "coordinate_frame"}, {"uint16_t", "type_mask"}},
           target_xyz),
       {}},
      {"POSITION_TARGET_LOCAL_NED",
       cat(F{{"uint32_t", "time_boot_ms"}, {"uint8_t", "coordinate_frame"}, {"uint16_t", "type_mask"}}, target_xyz),
       {}},
      {"TIMESYNC", {{"int64_t", "tc1"}, {"int64_t", "ts1"}}, {{"uint8_t", "target_system"}, {"uint8_t", "target_component"}}},
      {"EXTENDED_SYS_STATE", {{"uint8_t", "vtol_state"}, {"uint8_t", "landed_state"}}, {}},
      {"STATUSTEXT", {{"uint8_t", "severity"}, {"char", "text", 50}}, {{"uint16_t", "id"}, {"uint8_t", "chunk_seq"}}},
      {"ODOMETRY",
       cat(F{{"uint64_t", "time_usec"}, {"uint8_t", "frame_id"}, {"uint8_t", "child_frame_id"}},
           floats({"x", "y", "z"}), F{{"float", "q", 4}},
           floats({"vx", "vy", "vz", "rollspeed", "pitchspeed", "yawspeed"}),
           F{{"float", "pose_covariance", 21}, {"float", "velocity_covariance", 21}}),
       {{"uint8_t", "reset_counter"}, {"uint8_t", "estimator_type"}, {"int8_t", "quality"}}},
  };
}

struct NameCollector {
  std::vector<std::string> names;
  template <class T>
  void operator()(const char* name, const T&) {
    names.emplace_back(name);
  }
};

TEST(CrcExtra, PublishedValuesFollowFromTheDefinitions) {
  // The values DESIGN.md §8 lists (confirmed there against mavlink-mappings); the rest are
  // checked by the same derivation below and against mavlink-mappings in the interop test.
  std::map<std::string, int> published = {{"HEARTBEAT", 50}, {"COMMAND_LONG", 152}, {"COMMAND_ACK", 143},
                                          {"SET_POSITION_TARGET_LOCAL_NED", 143}, {"LOCAL_POSITION_NED", 185},
                                          {"ATTITUDE_QUATERNION", 246}, {"ODOMETRY", 91}};
  for (const auto& def : definitions()) {
    if (published.count(def.name) != 0) {
      EXPECT_EQ(crc_extra(def), published[def.name]) << def.name;
    }
  }
}

TEST(CrcExtra, EveryMessageMatchesItsDefinition) {
  const auto defs = definitions();
  int checked = 0;
  testing::for_each_message_type([&](auto m) {
    using M = decltype(m);
    const auto def = std::find_if(defs.begin(), defs.end(), [](const MessageDef& d) { return d.name == M::kName; });
    ASSERT_NE(def, defs.end()) << M::kName;
    SCOPED_TRACE(M::kName);
    EXPECT_EQ(M::kCrcExtra, crc_extra(*def));
    EXPECT_EQ(M::kBaseLength, payload_size(def->fields));
    EXPECT_EQ(M::kLength, payload_size(def->fields) + payload_size(def->extensions));
    // visit() hands out the fields in wire order: that order is the payload layout.
    NameCollector names;
    M::visit(m, names);
    std::vector<std::string> expected;
    for (const auto& f : wire_order(*def)) expected.push_back(f.name);
    EXPECT_EQ(names.names, expected);
    // And the parser's table carries the same constants.
    const MessageInfo* info = find_message_info(M::kMessageId);
    ASSERT_NE(info, nullptr);
    EXPECT_STREQ(info->name, M::kName);
    EXPECT_EQ(info->crc_extra, M::kCrcExtra);
    EXPECT_EQ(info->length, M::kLength);
    ++checked;
  });
  EXPECT_EQ(checked, 13);
  EXPECT_EQ(known_messages_end() - known_messages_begin(), 13);
}

}  // namespace
}  // namespace kestrel::mavlink
