// The librealsense D455 backend (capture issue, item 1), built only when CMake finds
// realsense2 (the configure output says whether; CMake option KESTREL_WITH_REALSENSE).
//
// It opens the camera by serial (or the first D400 found), streams Z16 at the configured size
// and rate, reads the intrinsics and the depth scale from the device, sets emitter and exposure,
// runs the post-processing chain (realsense_config.hpp) and stamps each frame with the middle of
// its exposure on the system clock (frame_clock.hpp). A missing camera, a disconnect (librealsense's
// devices-changed callback) or a stalled stream (no frame for frame_timeout_s) is reported, and the
// pipeline is restarted with back-off (stream_health.hpp) until it streams again or stop() is called.
#pragma once

#include <memory>

#include "kestrel/capture/backend.hpp"
#include "kestrel/capture/realsense_config.hpp"

namespace kestrel::capture {

// Whether this build has the backend.
bool realsense_backend_available();

// Throws std::invalid_argument for a bad config, and std::runtime_error saying so when this
// build has no RealSense backend. Opening the device happens in run(), not here.
std::unique_ptr<DepthBackend> make_realsense_backend(const RealSenseConfig& config);

}  // namespace kestrel::capture
