// PNG reading and writing through libpng (see image_io_png.h).
// libpng reports errors by longjmp to the setjmp of the call that began the work. Only the
// small functions below call setjmp, and none of them holds an object with a destructor, so
// the jump skips no C++ clean-up; buffers live in their callers.
#include "core/image_io_png.h"
#include "core/field.h"

#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/error.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

struct PngFile {
  std::FILE* fp = nullptr;
  ~PngFile() {
    if (fp) std::fclose(fp);
  }
};

void on_error(png_structp png, png_const_charp) {
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}  // kept off stderr (one error line)

struct Reader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~Reader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

// The header, with the transforms of PngPixels. False when libpng fails.
bool read_header(Reader& r, std::FILE* fp, png_uint_32& w, png_uint_32& h, int& channels,
                 int& bits) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, fp);
  png_read_info(r.png, r.info);
  const int type = png_get_color_type(r.png, r.info);
  const int depth = png_get_bit_depth(r.png, r.info);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(r.png);
  if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(r.png);
  if (type & PNG_COLOR_MASK_ALPHA || png_get_valid(r.png, r.info, PNG_INFO_tRNS))
    png_set_strip_alpha(r.png);
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  if (depth == 16) png_set_swap(r.png);
#endif
  png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  w = png_get_image_width(r.png, r.info);
  h = png_get_image_height(r.png, r.info);
  channels = png_get_channels(r.png, r.info);
  bits = png_get_bit_depth(r.png, r.info);
  return true;
}

bool read_rows(Reader& r, png_bytepp rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows);
  png_read_end(r.png, nullptr);
  return true;
}

struct Writer {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~Writer() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

bool write_all(Writer& wr, std::FILE* fp, int w, int h, int channels, int bits,
               const PngWriteOptions& o, png_bytepp rows) {
  if (setjmp(png_jmpbuf(wr.png))) return false;
  static const int types[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                              PNG_COLOR_TYPE_RGB_ALPHA};
  png_init_io(wr.png, fp);
  png_set_compression_level(wr.png, o.compression_level);
  if (o.huffman_only) png_set_compression_strategy(wr.png, Z_HUFFMAN_ONLY);
  if (o.paeth_only) png_set_filter(wr.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
  // Stored (level 0): the rows as they are, a filter would only cost time.
  if (o.compression_level == 0) png_set_filter(wr.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(wr.png, wr.info, png_uint_32(w), png_uint_32(h), bits, types[channels - 1],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(wr.png, wr.info);
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  if (bits == 16) png_set_swap(wr.png);
#endif
  png_write_image(wr.png, rows);
  png_write_end(wr.png, nullptr);
  return true;
}

}  // namespace

bool has_png_signature(const fs::path& path) {
  PngFile f{std::fopen(path.c_str(), "rb")};
  if (!f.fp) return false;
  png_byte sig[8];
  return std::fread(sig, 1, 8, f.fp) == 8 && png_sig_cmp(sig, 0, 8) == 0;
}

PngPixels read_png(const fs::path& path, long long max_pixels) {
  PngFile f{std::fopen(path.c_str(), "rb")};
  if (!f.fp)
    throw Error(path.string() + ": cannot open (" + std::string(std::strerror(errno)) + ")");
  Reader r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, on_error, on_warning);
  if (r.png) r.info = png_create_info_struct(r.png);
  if (!r.png || !r.info) throw Error(path.string() + ": out of memory reading a PNG");
  png_uint_32 w = 0, h = 0;
  PngPixels p;
  if (!read_header(r, f.fp, w, h, p.channels, p.bits))
    throw Error(path.string() + ": not a readable image");
  if (w == 0 || h == 0 || (long long)w * (long long)h > max_pixels || w > (1u << 30) ||
      h > (1u << 30))
    throw Error(path.string() + ": unreasonable image size");
  if ((p.channels != 1 && p.channels != 3) || (p.bits != 8 && p.bits != 16))
    throw Error(path.string() + ": unsupported PNG layout (" + std::to_string(p.channels) +
                " channels of " + std::to_string(p.bits) + " bits after expansion)");
  p.width = int(w);
  p.height = int(h);
  const std::size_t row = std::size_t(w) * std::size_t(p.channels) * std::size_t(p.bits / 8);
  p.bytes.resize(row * h);
  std::vector<png_bytep> rows(h);
  for (std::size_t y = 0; y < h; ++y) rows[y] = p.bytes.data() + y * row;
  if (!read_rows(r, rows.data())) throw Error(path.string() + ": truncated or corrupt image");
  return p;
}

void write_png_file(const fs::path& path, int w, int h, int channels, int bits, const void* pixels,
                    const PngWriteOptions& options, const fs::path& name_in_errors) {
  const std::string name = (name_in_errors.empty() ? path : name_in_errors).string();
  if (w <= 0 || h <= 0 || channels < 1 || channels > 4 || (bits != 8 && bits != 16))
    throw Error(name + ": cannot write a PNG of " + size_text(w, h) + ", " +
                std::to_string(channels) + " channels of " + std::to_string(bits) + " bits");
  PngFile f{std::fopen(path.c_str(), "wb")};
  if (!f.fp) throw Error(name + ": cannot write (" + std::string(std::strerror(errno)) + ")");
  Writer wr;
  wr.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, on_error, on_warning);
  if (wr.png) wr.info = png_create_info_struct(wr.png);
  if (!wr.png || !wr.info) throw Error(name + ": out of memory writing a PNG");
  const std::size_t row = std::size_t(w) * std::size_t(channels) * std::size_t(bits / 8);
  std::vector<png_bytep> rows(std::size_t(h), nullptr);
  auto* base = static_cast<png_bytep>(const_cast<void*>(pixels));
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = base + y * row;
  if (!write_all(wr, f.fp, w, h, channels, bits, options, rows.data()))
    throw Error(name + ": cannot write the PNG");
  const int closed = std::fclose(f.fp);
  f.fp = nullptr;
  if (closed != 0) throw Error(name + ": cannot write (" + std::string(std::strerror(errno)) + ")");
}

}  // namespace wc
