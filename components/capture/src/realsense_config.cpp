#include "kestrel/capture/realsense_config.hpp"

#include <stdexcept>

namespace kestrel::capture {
namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

bool is_depth_stream_fps(int fps) { return fps == 5 || fps == 15 || fps == 30 || fps == 60 || fps == 90; }

void RealSenseConfig::validate() const {
  check(width > 0 && height > 0, "width/height: must be positive");
  check(is_depth_stream_fps(fps), "fps: one of 5, 15, 30, 60, 90");
  check(frame_timeout_s >= 0.05 && frame_timeout_s <= 60.0, "frame_timeout_s: in [0.05, 60]");
  check(reconnect_initial_s > 0.0 && reconnect_max_s >= reconnect_initial_s && reconnect_max_s <= 600.0,
        "reconnect: need 0 < initial_backoff_s <= max_backoff_s <= 600");
  check(laser_power_mw >= 0.0 && laser_power_mw <= 360.0, "emitter.laser_power_mw: in [0, 360]");
  check(exposure_us >= 1.0 && exposure_us <= 200000.0, "exposure.exposure_us: in [1, 200000]");
  check(gain >= 16.0 && gain <= 248.0, "exposure.gain: in [16, 248]");
  check(decimation.magnitude >= 2 && decimation.magnitude <= 8, "filters.decimation.magnitude: in [2, 8]");
  check(spatial.magnitude >= 1 && spatial.magnitude <= 5, "filters.spatial.magnitude: in [1, 5]");
  check(spatial.smooth_alpha >= 0.25 && spatial.smooth_alpha <= 1.0, "filters.spatial.smooth_alpha: in [0.25, 1]");
  check(spatial.smooth_delta >= 1.0 && spatial.smooth_delta <= 50.0, "filters.spatial.smooth_delta: in [1, 50]");
  check(spatial.hole_fill >= 0 && spatial.hole_fill <= 5, "filters.spatial.hole_fill: in [0, 5]");
  check(temporal.smooth_alpha >= 0.0 && temporal.smooth_alpha <= 1.0, "filters.temporal.smooth_alpha: in [0, 1]");
  check(temporal.smooth_delta >= 1.0 && temporal.smooth_delta <= 100.0, "filters.temporal.smooth_delta: in [1, 100]");
  check(temporal.persistence >= 0 && temporal.persistence <= 8, "filters.temporal.persistence: in [0, 8]");
  check(hole_filling.mode >= 0 && hole_filling.mode <= 2, "filters.hole_filling.mode: 0, 1 or 2");
}

}  // namespace kestrel::capture
