// kestrel-scan-pcd: writes every perception/scan it receives as a PCD file (scan_pcd_writer.hpp),
// for CloudCompare or pcl_viewer. A tool, not a flight process: it links PCL's I/O (and VTK).
// perception/scan is host-local (shared memory), so it runs on the host perception runs on
// (components/perception/README.md, "PCL": what that costs a companion computer, and how to
// export scans on the ground instead).
//
//   kestrel-scan-pcd [--out-dir scans] [--encoding binary|ascii] [--count N] [--domain N] ...
//
// --count N: exit 0 after N files (0: until SIGINT/SIGTERM). A scan that cannot be decoded or
// written is counted (health `scans_refused`, `write_errors`), logged, and skipped.
#include <spdlog/spdlog.h>

#include <chrono>
#include <memory>
#include <string>

#include "kestrel/common/clock.hpp"
#include "kestrel/common/config.hpp"
#include "kestrel/mapping_export/scan_pcd_writer.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"

namespace {

using namespace kestrel;

class ScanPcdTool {
 public:
  ScanPcdTool(runtime::Node& node, const std::string& dir, perception::pcl_bridge::PcdEncoding encoding, long count)
      : node_(node),
        writer_(dir, encoding),
        count_(count),
        scans_(node, topics::perception_scan, [this](const kestrel_msgs::msg::Scan& msg) { on_scan(msg); }) {}

 private:
  void on_scan(const kestrel_msgs::msg::Scan& msg) {
    std::string path;
    const std::string error = writer_.write(msg, &path);
    const double now_s = steady_s();
    node_.health().clear_data_error_if_quiet(now_s);
    if (!error.empty()) {  // counted every time, logged and reported at most once a second
      node_.health().data_error(error.rfind("scan ", 0) == 0 ? "scans_refused" : "write_errors", error, now_s);
      return;
    }
    node_.health().count("scans_written");
    spdlog::debug("wrote {}", path);
    if (count_ > 0 && ++written_ >= count_) node_.request_stop(0);
  }

  runtime::Node& node_;
  mapping::ScanPcdWriter writer_;
  const long count_;
  long written_ = 0;
  runtime::Subscriber<kestrel_msgs::msg::Scan> scans_;  // last: delivers once the rest exists
};

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "scans", encoding = "binary", count = "0";
  runtime::ComponentSpec spec{"scan-pcd",
                              "Writes every perception/scan as a PCD file (CloudCompare, pcl_viewer)",
                              [&](runtime::Node& node, const Config&) {
                                if (encoding != "binary" && encoding != "ascii") {
                                  throw ConfigError("--encoding: '" + encoding + "' is neither binary nor ascii");
                                }
                                long n = 0;
                                try {
                                  std::size_t used = 0;
                                  n = std::stol(count, &used);
                                  if (used != count.size() || n < 0) throw std::invalid_argument(count);
                                } catch (const std::exception&) {
                                  throw ConfigError("--count: '" + count + "' is not a count (0: until stopped)");
                                }
                                return std::make_shared<ScanPcdTool>(node, out_dir,
                                                                     encoding == "ascii"
                                                                         ? perception::pcl_bridge::PcdEncoding::kAscii
                                                                         : perception::pcl_bridge::PcdEncoding::kBinary,
                                                                     n);
                              },
                              false,
                              {{"--out-dir", "directory for the PCD files (created if needed)", &out_dir},
                               {"--encoding", "binary (default) or ascii", &encoding},
                               {"--count", "exit after this many files (0: until SIGINT/SIGTERM)", &count}},
                              "kestrel-scan-pcd",
                              {}};
  return runtime::run_component(argc, argv, spec);
}
