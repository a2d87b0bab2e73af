// kestrel-capture's parameters and the choice of backend they make. Every key of
// config/capture.yaml is declared once (declare_parameters, capture_config.cpp) with its unit,
// range and meaning and bound to the field it fills; the field's initializer is its default. The
// loader, the shipped file and the README's table come from the same declarations.
#pragma once

#include <memory>
#include <string>

#include "kestrel/capture/backend.hpp"
#include "kestrel/capture/realsense_config.hpp"
#include "kestrel/capture/recorder.hpp"
#include "kestrel/capture/replay_backend.hpp"
#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"

namespace kestrel::capture {

enum class BackendKind { kReplay, kRealSense };

struct CaptureConfig {
  BackendKind backend = BackendKind::kReplay;
  std::string frame_id = "camera_depth_optical_frame";
  ReplayConfig replay;
  bool exit_at_end = true;             // replay.at_end: exit | idle
  double wait_for_subscriber_s = 0.0;  // replay: hold playback until every published topic has a reader
  RealSenseConfig realsense;
  RecorderConfig record;               // dir comes from --record-dir

  // Reads and checks every key (throws ConfigError naming file and key); the caller calls finish().
  static CaptureConfig from_config(const Config& c);
};

// Every key of config/capture.yaml, bound to the fields of `c` (common/parameters.hpp).
void declare_parameters(ParameterDeclarations& d, CaptureConfig& c);
// The declared defaults, with the values derived from them (what config/capture.yaml ships).
CaptureConfig default_capture_config();
// The declarations, for the shipped file and the README (kestrel-capture --print-params).
ParameterDocs capture_parameter_docs();

// The configured backend. Throws ConfigError naming the key for a folder that cannot be replayed
// (replay.path) or a backend this build lacks (backend).
std::unique_ptr<DepthBackend> make_backend(const CaptureConfig& config, const Config& source);

}  // namespace kestrel::capture
