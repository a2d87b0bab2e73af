// Speed of the MAVLink codec: encoding frames, and parsing a clean and a garbage-laden stream.
// Each case runs in blocks; the JSON on stdout gives median and p99 over the blocks. The parse
// rates are also given as a ratio to the CRC over the same bytes (a parser must at least do
// that), measured in the same run.
//   kestrel_bench_mavlink [--blocks N]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "block_timing.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/mavlink/crc.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"

namespace km = kestrel::mavlink;
using kestrel::bench::time_blocks;

namespace {

volatile std::uint64_t g_sink = 0;  // keeps the optimiser from deleting the work

km::Odometry sample_odometry(int i) {
  km::Odometry o;
  o.time_usec = 1000000ULL + static_cast<std::uint64_t>(i) * 10000;
  o.x = 1.0F + i * 0.01F;
  o.y = -2.0F;
  o.z = -1.5F;
  o.vx = 0.5F;
  for (std::size_t k = 0; k < 21; ++k) o.pose_covariance[k] = k % 7 == 0 ? 0.01F : 0.0F;
  o.frame_id = 1;
  o.child_frame_id = 12;
  o.estimator_type = 2;
  o.quality = 90;
  return o;
}

// A PX4-like mix: odometry, attitude, local position, heartbeats, acks.
std::vector<std::uint8_t> clean_stream(int frames) {
  km::Sender sender(1, 1);
  std::vector<std::uint8_t> out;
  auto add = [&](const km::EncodedFrame& f) { out.insert(out.end(), f.data(), f.data() + f.size); };
  for (int i = 0; i < frames; ++i) {
    switch (i % 5) {
      case 0: add(sender.encode(sample_odometry(i))); break;
      case 1: {
        km::AttitudeQuaternion a;
        a.time_boot_ms = static_cast<std::uint32_t>(i);
        a.q2 = 0.1F;
        add(sender.encode(a));
        break;
      }
      case 2: {
        km::LocalPositionNed p;
        p.time_boot_ms = static_cast<std::uint32_t>(i);
        p.x = 3.0F;
        p.vz = -0.2F;
        add(sender.encode(p));
        break;
      }
      case 3: {
        km::Heartbeat h;
        h.custom_mode = 6u << 16;
        h.type = 2;
        h.autopilot = 12;
        add(sender.encode(h));
        break;
      }
      default: {
        km::CommandAck c;
        c.command = 400;
        add(sender.encode(c));
      }
    }
  }
  return out;
}

std::vector<std::uint8_t> with_garbage(const std::vector<std::uint8_t>& clean, double garbage_fraction) {
  std::mt19937 rng(3);
  std::vector<std::uint8_t> out;
  std::uniform_real_distribution<double> u(0, 1);
  for (std::uint8_t b : clean) {
    if (u(rng) < garbage_fraction / 20) {
      for (int k = 0; k < 20; ++k) out.push_back(static_cast<std::uint8_t>(rng()));
    }
    out.push_back(b);
  }
  return out;
}

double parse_all(const std::vector<std::uint8_t>& stream, std::size_t chunk) {
  km::Parser parser;
  km::Frame f;
  std::uint64_t frames = 0;
  for (std::size_t i = 0; i < stream.size(); i += chunk) {
    parser.push(stream.data() + i, std::min(chunk, stream.size() - i));
    while (parser.next(f)) ++frames;
  }
  g_sink += frames;
  return static_cast<double>(frames);
}

// {"median", "p99", "unit"}, to 2 decimals.
kestrel::json::Json result(const kestrel::Percentiles& p, const char* unit) {
  return {{"median", kestrel::json::rounded(p.p50, 2)}, {"p99", kestrel::json::rounded(p.p99, 2)}, {"unit", unit}};
}

}  // namespace

int main(int argc, char** argv) {
  int blocks = 31;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--blocks") == 0) blocks = std::max(5, std::atoi(argv[i + 1]));

  constexpr int kEncodes = 20000;
  km::Sender sender(1, 1);
  const km::Odometry odom = sample_odometry(1);
  const auto encode_odom = time_blocks(blocks, kEncodes, [&] {
    for (int i = 0; i < kEncodes; ++i) g_sink += sender.encode(odom).size;
  });
  const km::Heartbeat hb;
  const auto encode_hb = time_blocks(blocks, kEncodes, [&] {
    for (int i = 0; i < kEncodes; ++i) g_sink += sender.encode(hb).size;
  });

  const auto clean = clean_stream(5000);
  const auto dirty = with_garbage(clean, 0.10);
  const double clean_frames = parse_all(clean, 512);
  const auto parse_clean = time_blocks(blocks, clean_frames, [&] { parse_all(clean, 512); });
  const auto parse_clean_bytewise = time_blocks(blocks, clean_frames, [&] { parse_all(clean, 1); });
  const auto parse_dirty = time_blocks(blocks, clean_frames, [&] { parse_all(dirty, 512); });
  const auto crc_clean = time_blocks(blocks, clean_frames, [&] { g_sink += km::crc16_mcrf4xx(clean.data(), clean.size()); });

  const double mb = static_cast<double>(clean.size()) / 1e6;
  using kestrel::json::rounded;
  kestrel::json::Json j;
  j["benchmark"] = "kestrel_mavlink";
  j["blocks"] = blocks;
  j["stream"] = {{"frames", static_cast<std::uint64_t>(clean_frames)},
                 {"bytes", clean.size()},
                 {"garbage_bytes", dirty.size() - clean.size()}};
  j["results"] = {{"encode_odometry_ns", result(encode_odom, "ns/frame")},
                  {"encode_heartbeat_ns", result(encode_hb, "ns/frame")},
                  {"parse_clean_ns", result(parse_clean, "ns/frame")},
                  {"parse_clean_bytewise_ns", result(parse_clean_bytewise, "ns/frame")},
                  {"parse_10pct_garbage_ns", result(parse_dirty, "ns/frame")},
                  {"crc_only_ns", result(crc_clean, "ns/frame")}};
  j["parse_clean_MB_per_s"] = rounded(mb / (parse_clean.p50 * clean_frames * 1e-9), 1);
  j["parse_vs_crc_only_ratio"] = rounded(parse_clean.p50 / crc_clean.p50, 2);
  std::fputs(kestrel::json::to_text(j).c_str(), stdout);
  return 0;
}
