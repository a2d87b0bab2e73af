#include "compression.hpp"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <stdexcept>

namespace kestrel::recording::detail {

uint32_t crc32_update(uint32_t crc, const uint8_t* data, std::size_t size) {
  // zlib's crc32 takes a uInt length: feed large buffers in pieces.
  uLong c = crc;
  while (size > 0) {
    const uInt n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    c = ::crc32(c, data, n);
    data += n;
    size -= n;
  }
  return static_cast<uint32_t>(c);
}

struct Compressor::Impl {
  ZSTD_CCtx* zstd = nullptr;
  ~Impl() {
    if (zstd != nullptr) ZSTD_freeCCtx(zstd);
  }
};

Compressor::Compressor(Compression c, int zstd_level)
    : compression_(c), zstd_level_(zstd_level), impl_(std::make_unique<Impl>()) {
  if (c == Compression::Zstd) {
    impl_->zstd = ZSTD_createCCtx();
    if (impl_->zstd == nullptr) throw std::runtime_error("zstd: cannot create a compression context");
  }
}

Compressor::~Compressor() = default;

void Compressor::compress(const uint8_t* src, std::size_t size, std::vector<uint8_t>* out) {
  switch (compression_) {
    case Compression::None:
      out->assign(src, src + size);
      return;
    case Compression::Zstd: {
      out->resize(ZSTD_compressBound(size));
      const std::size_t n = ZSTD_compressCCtx(impl_->zstd, out->data(), out->size(), src, size, zstd_level_);
      if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
      out->resize(n);
      return;
    }
    case Compression::Lz4: {
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = size;  // lets a reader size its buffer from the frame alone
      out->resize(LZ4F_compressFrameBound(size, &prefs));
      const std::size_t n = LZ4F_compressFrame(out->data(), out->size(), src, size, &prefs);
      if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
      out->resize(n);
      return;
    }
  }
}

namespace {

std::string lz4_frame_decompress(const uint8_t* src, std::size_t size, std::vector<uint8_t>* out) {
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) return "lz4: cannot create a context";
  std::size_t written = 0, consumed = 0;
  std::string problem;
  while (true) {
    std::size_t dst_left = out->size() - written;
    std::size_t src_left = size - consumed;
    const std::size_t hint = LZ4F_decompress(ctx, out->data() + written, &dst_left, src + consumed, &src_left, nullptr);
    if (LZ4F_isError(hint)) {
      problem = std::string("lz4: ") + LZ4F_getErrorName(hint);
      break;
    }
    written += dst_left;
    consumed += src_left;
    if (hint == 0) break;  // the frame is complete
    if (consumed == size) {
      problem = "lz4: the frame ends early";
      break;
    }
    if (dst_left == 0 && src_left == 0) {  // no progress: the output is full, or the frame is stuck
      problem = written == out->size() ? "lz4: the frame holds more than the chunk's uncompressed size"
                                       : "lz4: the frame makes no progress";
      break;
    }
  }
  LZ4F_freeDecompressionContext(ctx);
  if (problem.empty() && written != out->size()) {
    problem = "lz4: decompressed to " + std::to_string(written) + " bytes, the chunk says " + std::to_string(out->size());
  }
  return problem;
}

}  // namespace

std::string decompress(const std::string& compression, const uint8_t* src, std::size_t size,
                       uint64_t uncompressed_size, std::vector<uint8_t>* out) {
  if (compression.empty()) {
    if (size != uncompressed_size) {
      return "an uncompressed chunk of " + std::to_string(size) + " bytes that says it holds " +
             std::to_string(uncompressed_size);
    }
    out->assign(src, src + size);
    return "";
  }
  // A corrupt size field must not make us allocate terabytes: no codec here expands a chunk
  // more than this (zstd's limit is far beyond it; real chunks are a few MB).
  if (uncompressed_size > (uint64_t{1} << 34)) {
    return "a chunk that says it decompresses to " + std::to_string(uncompressed_size) + " bytes";
  }
  out->resize(uncompressed_size);
  if (compression == "zstd") {
    const std::size_t n = ZSTD_decompress(out->data(), out->size(), src, size);
    if (ZSTD_isError(n)) return std::string("zstd: ") + ZSTD_getErrorName(n);
    if (n != uncompressed_size) {
      return "zstd: decompressed to " + std::to_string(n) + " bytes, the chunk says " + std::to_string(uncompressed_size);
    }
    return "";
  }
  if (compression == "lz4") return lz4_frame_decompress(src, size, out);
  return "unknown chunk compression '" + compression + "' (known: zstd, lz4, none)";
}

}  // namespace kestrel::recording::detail
