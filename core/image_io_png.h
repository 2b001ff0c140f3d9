// PNG through libpng directly (docs/startup.md): the hot paths — flow and sfs frames, recon's
// input.####.png, the foam and height maps of export, the contact sheet — read and write PNG
// without loading OpenImageIO (core/media.h). libpng's own warning and error lines are kept
// off stderr: a failure is one wc::Error naming the file.
#pragma once
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

namespace wc {

// True when the file begins with the PNG signature (false when it cannot be read).
bool has_png_signature(const std::filesystem::path& path);

// The samples of a PNG as stored, made regular: palette images expanded to RGB, grey of 1, 2
// or 4 bits expanded to 8, an alpha channel (and tRNS transparency) dropped — colour samples
// are returned as the file stores them (unassociated), no gamma applied. 16-bit samples are in
// host byte order.
struct PngPixels {
  int width = 0, height = 0;
  int channels = 0;                 // 1 (grey) or 3 (RGB)
  int bits = 8;                     // 8 or 16
  std::vector<std::uint8_t> bytes;  // rows from the top; 16-bit: 2 bytes a sample
  std::uint16_t sample16(std::size_t i) const {
    std::uint16_t v;
    std::memcpy(&v, bytes.data() + 2 * i, 2);
    return v;
  }
};

// Throws Error "<file>: not a readable image" when the header does not decode, "<file>:
// unreasonable image size" past `max_pixels`, "<file>: truncated or corrupt image" when the
// pixels do not.
PngPixels read_png(const std::filesystem::path& path, long long max_pixels = 1ll << 28);

struct PngWriteOptions {
  int compression_level = 6;  // zlib's 0..9
  // Huffman coding only (Z_HUFFMAN_ONLY): on recon's frames 27 % less CPU than level 1's
  // default strategy and 16 % smaller (the PNG filters already remove what matching finds).
  bool huffman_only = false;
  // Every row Paeth-filtered instead of libpng's per-row choice among the five filters (which
  // tries them all): on recon's input frames with Huffman coding, 25 % less CPU for files of
  // the same size within 1 % (the pot's first 40 frames: 0.3 % larger in all).
  bool paeth_only = false;
};

// Writes `channels` (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA) samples of `bits` (8 or 16, host
// byte order) a pixel, rows from the top, to `path` — not atomically by itself (callers write
// to an AtomicFile's temp()). Throws Error naming `name_in_errors` (the path when empty).
void write_png_file(const std::filesystem::path& path, int width, int height, int channels,
                    int bits, const void* pixels, const PngWriteOptions& options = {},
                    const std::filesystem::path& name_in_errors = {});

}  // namespace wc
