#include "core/exr_io.h"

#include <ImathBox.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <half.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <optional>
#include <system_error>

#include "core/error.h"
#include "core/exr_write_plain.h"
#include "core/input_file.h"

namespace wc {

ExrCompression parse_exr_compression(const std::string& name, const std::string& what) {
  if (name == "none") return ExrCompression::None;
  if (name == "rle") return ExrCompression::Rle;
  if (name == "zip") return ExrCompression::Zip;
  throw UsageError(what + ": " + name + " is not one of none, rle, zip");
}

std::string exr_compression_name(ExrCompression c) {
  switch (c) {
    case ExrCompression::None:
      return "none";
    case ExrCompression::Rle:
      return "rle";
    case ExrCompression::Zip:
      return "zip";
  }
  return "none";
}

namespace {
Imf::Compression imf_compression(ExrCompression c) {
  return c == ExrCompression::None  ? Imf::NO_COMPRESSION
         : c == ExrCompression::Rle ? Imf::RLE_COMPRESSION
                                    : Imf::ZIP_COMPRESSION;
}
}  // namespace

void write_exr(const std::filesystem::path& path, const std::vector<ExrChannelOut>& channels,
               ExrCompression compression) {
  if (channels.empty()) throw Error(path.string() + ": no channels to write");
  const int w = channels[0].field->width(), h = channels[0].field->height();
  std::vector<ExrStridedChannel> strided;  // a Field is a channel of stride 1
  for (const auto& c : channels) {
    if (c.field->width() != w || c.field->height() != h)
      throw Error(path.string() + ": channel " + c.name + " differs in size");
    strided.push_back({c.name, c.field->data(), 1, c.type});
  }
  write_exr(path, w, h, strided, {}, compression);
}

void write_exr(const std::filesystem::path& path, int width, int height,
               const std::vector<ExrStridedChannel>& channels,
               const std::vector<std::pair<std::string, std::string>>& strings,
               ExrCompression compression) {
  if (channels.empty()) throw Error(path.string() + ": no channels to write");
  if (width <= 0 || height <= 0) throw Error(path.string() + ": empty image");
  // Uncompressed: the same bytes in a few system calls (core/exr_write_plain.h).
  if (compression == ExrCompression::None && strings.empty() &&
      write_exr_plain(path, width, height, channels))
    return;
  Imf::Header header(width, height);
  header.compression() = imf_compression(compression);
  for (const auto& [name, value] : strings) header.insert(name, Imf::StringAttribute(value));
  Imf::FrameBuffer fb;
  const std::size_t n = std::size_t(width) * std::size_t(height);
  std::vector<std::vector<half>> halves;  // OpenEXR writes a HALF channel from HALF data only
  halves.reserve(channels.size());
  for (const ExrStridedChannel& c : channels) {
    if (c.type == ChannelType::Float) {
      header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
      const std::size_t xs = sizeof(float) * c.stride;
      fb.insert(c.name, Imf::Slice(Imf::FLOAT, (char*)c.base, xs, xs * std::size_t(width)));
    } else {
      header.channels().insert(c.name, Imf::Channel(Imf::HALF));
      auto& hv = halves.emplace_back(n);
      for (std::size_t i = 0; i < n; ++i) hv[i] = half(c.base[i * c.stride]);
      fb.insert(c.name, Imf::Slice(Imf::HALF, (char*)hv.data(), sizeof(half),
                                   sizeof(half) * std::size_t(width)));
    }
  }
  try {
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(height);
  } catch (const std::exception& e) {
    throw Error(path.string() + ": cannot write EXR (" + e.what() + ")");
  }
}

namespace {

// The data window of a single-part EXR as its header states it, read without OpenEXR, whose
// InputFile sizes buffers from the header before we could look: an attribute of an unknown
// type claiming 2 GB in a 300-byte file made it allocate (and, under ASan, fill) 2 GB (found
// by the patch_frame fuzzer: 5 exec/s). Layout: magic 76 2f 31 01, int32 version flags, then
// attributes (name NUL, type NUL, int32 size, value) up to an empty name. An attribute larger
// than the file is an Error; nullopt when the bytes do not parse otherwise (OpenEXR then says
// why).
struct Box {
  long long w, h;
};
std::optional<Box> header_data_window(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::vector<char> b(std::size_t(std::min<std::uintmax_t>(file_size, std::uintmax_t(1) << 16)));
  in.read(b.data(), std::streamsize(b.size()));
  const std::size_t n = std::size_t(in.gcount());
  const auto u8 = [&](std::size_t i) { return static_cast<unsigned char>(b[i]); };
  const auto i32 = [&](std::size_t i) {
    return std::int32_t(std::uint32_t(u8(i)) | std::uint32_t(u8(i + 1)) << 8 |
                        std::uint32_t(u8(i + 2)) << 16 | std::uint32_t(u8(i + 3)) << 24);
  };
  if (n < 8 || u8(0) != 0x76 || u8(1) != 0x2f || u8(2) != 0x31 || u8(3) != 0x01)
    return std::nullopt;
  if (i32(4) & 0x1000) return std::nullopt;  // multi-part: left to OpenEXR
  std::size_t p = 8;
  const auto cstr = [&](std::string& out) {
    out.clear();
    while (p < n && b[p] != '\0' && out.size() < 256) out += b[p++];
    if (p >= n || b[p] != '\0') return false;
    ++p;
    return true;
  };
  std::string name, type;
  std::optional<Box> window;
  while (cstr(name) && !name.empty()) {
    if (!cstr(type) || p + 4 > n) return std::nullopt;
    const std::int32_t size = i32(p);
    p += 4;
    if (size < 0 || p + std::uintmax_t(size) > file_size)
      throw Error(path.string() + ": damaged EXR header (attribute " + name + " claims " +
                  std::to_string(size) + " bytes, the file has " + std::to_string(file_size) + ")");
    if (p + std::size_t(size) > n) return std::nullopt;  // a header past 64 KiB: OpenEXR's
    if (name == "dataWindow" && type == "box2i" && size == 16)
      window = Box{(long long)i32(p + 8) - i32(p) + 1, (long long)i32(p + 12) - i32(p + 4) + 1};
    p += std::size_t(size);
  }
  return window;
}

// The size limits every EXR read obeys, then the caller's own (options.check_size).
void check_window(const std::filesystem::path& path, long long w64, long long h64,
                  const ExrReadOptions& options) {
  if (w64 <= 0 || h64 <= 0 || w64 > 65536 || h64 > 65536 || w64 * h64 > (1ll << 28))
    throw Error(path.string() + ": unreasonable EXR size " + size_text(w64, h64));
  if (options.check_size) options.check_size(int(w64), int(h64));
}

}  // namespace

ExrImage read_exr(const std::filesystem::path& path, const ExrReadOptions& options) {
  check_input_file(path, "an EXR file");  // not a device or a pipe (docs/reliability.md)
  // Checked before OpenEXR sizes anything; again below only where OpenEXR's window differs
  // (a header the pre-parse left to OpenEXR).
  const std::optional<Box> box = header_data_window(path);
  if (box) check_window(path, box->w, box->h, options);
  ExrImage img;
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const long long w64 = (long long)dw.max.x - dw.min.x + 1;
    const long long h64 = (long long)dw.max.y - dw.min.y + 1;
    if (!box || box->w != w64 || box->h != h64) check_window(path, w64, h64, options);
    img.width = int(w64);
    img.height = int(h64);
    for (auto it = file.header().begin(); it != file.header().end(); ++it)
      if (const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
        img.strings[it.name()] = a->value();
    const auto wanted = [&](const char* name) {
      if (options.channels.empty()) return true;
      for (const std::string& c : options.channels)
        if (c == name) return true;
      return false;
    };
    Imf::FrameBuffer fb;
    const std::size_t row_bytes = sizeof(float) * std::size_t(img.width);
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      const Imf::Channel& ch = it.channel();
      if (!wanted(it.name())) continue;
      if (ch.xSampling != 1 || ch.ySampling != 1)
        throw Error(path.string() + ": channel " + it.name() + " is subsampled");
      auto& f = img.channels[it.name()] = Field(img.width, img.height);
      img.types[it.name()] = ch.type == Imf::HALF ? ChannelType::Half : ChannelType::Float;
      char* base = (char*)f.data() - (std::ptrdiff_t(dw.min.x) * sizeof(float)) -
                   std::ptrdiff_t(dw.min.y) * std::ptrdiff_t(row_bytes);
      fb.insert(it.name(), Imf::Slice(Imf::FLOAT, base, sizeof(float), row_bytes));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path.string() + ": not a readable EXR file (" + e.what() + ")");
  }
  return img;
}

}  // namespace wc
