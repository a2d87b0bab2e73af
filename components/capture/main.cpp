// kestrel-capture: depth for the stack — a RealSense D455 (when built with librealsense2) or a
// replay of recorded depth (TUM RGB-D / Bonn layout, or a folder this process recorded).
//   kestrel-capture [--config config/capture.yaml] [--set key=value] [--record-dir DIR] ...
// README.md has the topics, parameters and failure behaviour; the work is in kestrel_capture.
#include "capture_process.hpp"
#include "kestrel/capture/capture_config.hpp"
#include "kestrel/runtime/component.hpp"

int main(int argc, char** argv) {
  std::string record_dir;
  kestrel::runtime::ComponentSpec spec;
  spec.name = "capture";
  spec.binary = "kestrel-capture";
  spec.summary = "Depth capture: RealSense D455 or replay of recorded depth; publishes image + intrinsics";
  spec.parameters = kestrel::capture::capture_parameter_docs;
  spec.start = [&record_dir](kestrel::runtime::Node& node, const kestrel::Config& config) {
    return std::make_shared<kestrel::capture::process::CaptureProcess>(node, config, record_dir);
  };
  spec.extra_flags = {{"--record-dir", "write every published frame (and pose) into this new folder", &record_dir}};
  return kestrel::runtime::run_component(argc, argv, spec);
}
