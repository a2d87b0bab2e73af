// 16-bit single-channel PNG files, the lossless depth format of TUM RGB-D, Bonn and Kestrel's
// own recordings. OpenCV's imgcodecs does the coding; it stays out of this header.
// Thread safe (no shared state).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kestrel::capture {

enum class PngStatus {
  kOk,
  kMissing,      // no such file
  kUnreadable,   // exists but cannot be read (permissions, I/O error)
  kCorrupt,      // not a PNG, or truncated / damaged data
  kWrongFormat,  // a good image that is not 16-bit single channel
};
const char* to_string(PngStatus s);

struct DepthPng {
  PngStatus status = PngStatus::kMissing;
  std::string message;  // "<path>: ..." when status != kOk
  int width = 0;
  int height = 0;
  std::vector<uint16_t> pixels;  // row-major, width * height
};

DepthPng read_depth_png(const std::string& path);

// Writes pixels (row-major) as a 16-bit grayscale PNG, compression 0 (none) .. 9 (smallest),
// atomically: a temporary file renamed into place, so a reader never sees half a file.
// Returns an empty string on success, else one line naming the file.
std::string write_depth_png(const std::string& path, int width, int height, const uint16_t* pixels,
                            int compression = 1);

}  // namespace kestrel::capture
