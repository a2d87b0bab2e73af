#include "kestrel/capture/depth_png.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace kestrel::capture {
namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::string describe_type(const cv::Mat& m) {
  const int depth = m.depth();
  const char* d = depth == CV_8U ? "8-bit" : depth == CV_16U ? "16-bit" : depth == CV_16S ? "16-bit signed"
                                                                                          : "non-integer";
  return std::string(d) + " " + std::to_string(m.channels()) + "-channel";
}

}  // namespace

const char* to_string(PngStatus s) {
  switch (s) {
    case PngStatus::kOk: return "ok";
    case PngStatus::kMissing: return "missing";
    case PngStatus::kUnreadable: return "unreadable";
    case PngStatus::kCorrupt: return "corrupt";
    case PngStatus::kWrongFormat: return "wrong format";
  }
  return "?";
}

DepthPng read_depth_png(const std::string& path) {
  DepthPng out;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    out.status = err == ENOENT ? PngStatus::kMissing : PngStatus::kUnreadable;
    out.message = path + ": " + (err == ENOENT ? "no such file" : std::strerror(err));
    return out;
  }
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    out.status = PngStatus::kUnreadable;
    out.message = path + ": read error";
    return out;
  }
  // Checked here so that a text file or an empty file is called what it is, without asking the decoder.
  if (bytes.size() < sizeof kPngSignature || std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) != 0) {
    out.status = PngStatus::kCorrupt;
    out.message = path + ": not a PNG file (" + std::to_string(bytes.size()) + " bytes, no PNG signature)";
    return out;
  }
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    image.release();
  }
  if (image.empty()) {
    out.status = PngStatus::kCorrupt;
    out.message = path + ": damaged or truncated PNG data (" + std::to_string(bytes.size()) + " bytes)";
    return out;
  }
  out.width = image.cols;
  out.height = image.rows;
  if (image.type() != CV_16UC1) {
    out.status = PngStatus::kWrongFormat;
    out.message = path + ": " + describe_type(image) + " " + std::to_string(image.cols) + "x" +
                  std::to_string(image.rows) + " image, expected 16-bit single-channel depth";
    return out;
  }
  out.pixels.resize(static_cast<std::size_t>(image.cols) * image.rows);
  for (int r = 0; r < image.rows; ++r) {
    std::memcpy(out.pixels.data() + static_cast<std::size_t>(r) * image.cols, image.ptr<uint16_t>(r),
                static_cast<std::size_t>(image.cols) * sizeof(uint16_t));
  }
  out.status = PngStatus::kOk;
  return out;
}

std::string write_depth_png(const std::string& path, int width, int height, const uint16_t* pixels, int compression) {
  if (width <= 0 || height <= 0) return path + ": cannot write an empty image";
  // imencode does not write through const data; the Mat header only borrows the pixels.
  const cv::Mat image(height, width, CV_16UC1, const_cast<uint16_t*>(pixels));
  std::vector<unsigned char> bytes;
  try {
    if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, compression})) {
      return path + ": PNG encoding failed";
    }
  } catch (const cv::Exception& e) {
    return path + ": PNG encoding failed: " + e.what();
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return tmp + ": cannot create: " + std::strerror(errno);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      const std::string why = std::strerror(errno);
      std::remove(tmp.c_str());
      return tmp + ": write failed: " + why;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    return path + ": rename failed: " + why;
  }
  return {};
}

}  // namespace kestrel::capture
