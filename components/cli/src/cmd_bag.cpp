// kestrel bag info / recover: a recording's contents from its summary, and a complete, indexed
// copy of what a damaged one still holds.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "kestrel/recording/bag_info.hpp"
#include "kestrel/recording/mcap_reader.hpp"
#include "kestrel/recording/mcap_recover.hpp"

namespace kestrel::cli {

namespace rec = kestrel::recording;

int bag_info(const std::string& path, bool verify) {
  try {
    const rec::McapReader file(path);
    std::cout << rec::bag_info_text(file) << std::flush;
    int code = 0;
    if (!file.indexed()) {
      std::cerr << "kestrel bag info: " << path << ": " << file.summary_problem() << "\n";
      if (!file.damage().empty()) {
        std::cerr << "kestrel bag info: " << path << ": offset " << file.damage_offset() << ": " << file.damage() << "\n";
      }
      std::cerr << "kestrel bag info: `kestrel bag recover " << path << "` writes an indexed copy of what can be read\n";
      code = 1;
    }
    for (const auto& p : file.scan_problems()) {
      std::cerr << "kestrel bag info: " << p << "\n";
      code = 1;
    }
    if (verify) {
      const auto problems = file.verify();
      for (const auto& p : problems) std::cerr << "kestrel bag info: " << p << "\n";
      std::cout << "Verified:          "
                << (problems.empty() ? "every chunk's CRC, records and message index, the statistics and the data CRC"
                                     : std::to_string(problems.size()) + " problems (above)")
                << "\n";
      if (!problems.empty()) code = 1;
    }
    return code;
  } catch (const rec::McapError& e) {
    std::cerr << "kestrel bag info: " << e.what() << "\n";
    return 2;
  }
}

int bag_recover(const std::string& in, const std::string& out_arg, const std::string& compression) {
  std::string out = out_arg;
  if (out.empty()) {
    const std::filesystem::path p(in);
    out = (p.parent_path() / (p.stem().string() + ".recovered" + p.extension().string())).string();
  }
  rec::McapWriterOptions o;
  o.library = "kestrel bag recover";
  if (!rec::parse_compression(compression, &o.compression)) {
    std::cerr << "kestrel bag recover: --compression '" << compression << "': expected zstd, lz4 or none\n";
    return 2;
  }
  try {
    const rec::RecoverResult r = rec::recover(in, out, o);
    if (!r.damage.empty()) std::cerr << "kestrel bag recover: " << in << ": " << r.damage << "\n";
    for (const auto& p : r.problems) std::cerr << "kestrel bag recover: " << p << " (skipped)\n";
    std::cout << "kestrel bag recover: " << out << ": " << r.messages << " messages from " << r.chunks << " chunks";
    if (r.messages > 0) {
      std::cout << ", " << rec::describe_time(r.first_log_time) << " to " << rec::describe_time(r.last_log_time);
    }
    std::cout << (r.chunks_skipped > 0 ? "; " + std::to_string(r.chunks_skipped) + " unreadable chunks skipped" : "")
              << "\n";
    return 0;
  } catch (const rec::McapError& e) {
    std::cerr << "kestrel bag recover: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace kestrel::cli
