// kestrel-capture's parameters (config/capture.yaml, every key required and documented there)
// and the choice of backend they make.
#pragma once

#include <memory>
#include <string>

#include "kestrel/capture/backend.hpp"
#include "kestrel/capture/realsense_config.hpp"
#include "kestrel/capture/recorder.hpp"
#include "kestrel/capture/replay_backend.hpp"
#include "kestrel/common/config.hpp"

namespace kestrel::capture {

enum class BackendKind { kReplay, kRealSense };

struct CaptureConfig {
  BackendKind backend = BackendKind::kReplay;
  std::string frame_id = "camera_depth_optical_frame";
  ReplayConfig replay;
  bool exit_at_end = true;             // replay.at_end: exit | idle
  double wait_for_subscriber_s = 0.0;  // replay: hold playback until every published topic has a reader, at most this long
  RealSenseConfig realsense;
  RecorderConfig record;               // dir comes from --record-dir

  // Reads and checks every key (throws ConfigError naming file and key); the caller calls finish().
  static CaptureConfig from_config(const Config& c);
};

// The configured backend. Throws ConfigError naming the key for a folder that cannot be replayed
// (replay.path) or a backend this build lacks (backend).
std::unique_ptr<DepthBackend> make_backend(const CaptureConfig& config, const Config& source);

}  // namespace kestrel::capture
