// Parameters of the librealsense D455 backend (capture issue, item 1). Parsed and checked in
// every build, so config/capture.yaml is validated even where librealsense is absent; what
// only the device can check (a rate it does not stream, an option value outside its range) is
// checked when it connects and reported naming the key.
//
// Filters run in Intel's recommended order ("Depth Post-Processing for Intel RealSense D400
// Depth Cameras"): decimation -> depth-to-disparity -> spatial -> temporal -> disparity-to-depth
// -> hole filling; each one is switched on and tuned here. Option names are librealsense's.
#pragma once

#include <string>

namespace kestrel::capture {

enum class EmitterMode { kOff, kLaser, kLaserAuto };

// The rates the D455 streams depth at: 5, 15, 30, 60 or 90 frames per second.
bool is_depth_stream_fps(int fps);

struct RealSenseConfig {
  std::string serial;          // empty: the first D400-series device found
  int width = 848;             // px, Z16
  int height = 480;
  int fps = 30;                // 5, 15, 30, 60 or 90
  double frame_timeout_s = 1.0;     // no frame for this long: stalled -> reconnect
  double reconnect_initial_s = 0.5; // back-off between attempts doubles up to reconnect_max_s
  double reconnect_max_s = 8.0;
  bool global_time = true;     // librealsense's device->system clock mapping (RS2_OPTION_GLOBAL_TIME_ENABLED)

  EmitterMode emitter = EmitterMode::kLaser;
  double laser_power_mw = 150.0;    // RS2_OPTION_LASER_POWER, D455: 0..360
  bool auto_exposure = true;
  double exposure_us = 8500.0;      // manual exposure (auto_exposure false), RS2_OPTION_EXPOSURE
  double gain = 16.0;               // manual gain, RS2_OPTION_GAIN

  struct Decimation { bool enabled = false; int magnitude = 2; } decimation;   // 2..8: output is 1/magnitude per axis
  struct Disparity { bool enabled = true; } disparity;  // spatial/temporal work in disparity (as Intel recommends)
  struct Spatial {
    bool enabled = false;
    int magnitude = 2;           // iterations 1..5
    double smooth_alpha = 0.5;   // 0.25..1
    double smooth_delta = 20.0;  // 1..50, disparity units
    int hole_fill = 0;           // 0..5 (0: none, 1: 2 px, ... 5: unlimited)
  } spatial;
  struct Temporal {
    bool enabled = false;
    double smooth_alpha = 0.4;   // 0..1
    double smooth_delta = 20.0;  // 1..100
    int persistence = 3;         // 0..8 (3: valid in 2 of the last 4 frames)
  } temporal;
  struct HoleFilling {
    bool enabled = false;
    int mode = 1;                // 0 fill from left, 1 farthest from around, 2 nearest from around
  } hole_filling;

  // Throws std::invalid_argument naming the field ("fps: ...").
  void validate() const;
};

}  // namespace kestrel::capture
