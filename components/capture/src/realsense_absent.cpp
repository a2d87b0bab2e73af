// The RealSense backend's entry points in a build without librealsense2: the backend is not
// there, and asking for it says so (kestrel-capture turns this into one line and exit 2).
#include <stdexcept>

#include "kestrel/capture/realsense_backend.hpp"

namespace kestrel::capture {

bool realsense_backend_available() { return false; }

std::unique_ptr<DepthBackend> make_realsense_backend(const RealSenseConfig& config) {
  config.validate();
  throw std::runtime_error(
      "this build of kestrel-capture has no RealSense backend: librealsense2 was not found when it was configured "
      "(install Intel's librealsense2-dev and re-run cmake; components/capture/README.md)");
}

}  // namespace kestrel::capture
