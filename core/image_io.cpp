#include "core/image_io.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/exr_io.h"
#include "core/image_io_png.h"
#include "core/media.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const fs::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

bool has_exr_magic(const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char m[4] = {0, 0, 0, 0};
  const bool ok = std::fread(m, 1, 4, f) == 4;
  std::fclose(f);
  return ok && m[0] == 0x76 && m[1] == 0x2f && m[2] == 0x31 && m[3] == 0x01;
}

// Brightness of one pixel of `nc` samples in [0,1] (Rec. 601 luma of colour, the first
// sample of grey or grey + alpha).
float brightness(const float* p, int nc) {
  return nc >= 3 ? 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2] : p[0];
}

Field grey_from_png(const fs::path& path) {
  const PngPixels png = read_png(path);
  const int w = png.width, h = png.height, nc = png.channels;
  Field f(w, h);
  float p[3];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = (std::size_t(y) * w + x) * nc;
      for (int c = 0; c < nc; ++c)
        p[c] = png.bits == 8 ? float(png.bytes[i + c]) / 255.0f
                             : float(png.sample16(i + c)) / 65535.0f;
      f(x, y) = brightness(p, nc);
    }
  return f;
}

Field grey_from_exr(const fs::path& path) {
  ExrImage img = read_exr(path);
  auto& ch = img.channels;
  if (ch.count("R") && ch.count("G") && ch.count("B")) {
    Field f(img.width, img.height);
    const Field &r = ch.at("R"), &g = ch.at("G"), &b = ch.at("B");
    for (std::size_t k = 0; k < f.size(); ++k) {
      const float p[3] = {r.data()[k], g.data()[k], b.data()[k]};
      f.data()[k] = brightness(p, 3);
    }
    return f;
  }
  if (ch.count("Y")) return std::move(ch.at("Y"));
  if (ch.size() == 1) return std::move(ch.begin()->second);
  std::string names;
  for (const auto& [name, field] : ch) names += (names.empty() ? "" : ", ") + name;
  throw Error(path.string() + ": EXR channels " + (names.empty() ? "(none)" : names) +
              ": expected Y, or R, G and B, or a single channel");
}

// Any other format: OpenImageIO, in the media module.
Field grey_from_media(const fs::path& path) {
  const media::ImageRead r =
      media::read_image_file(path.string(), media::ReadRequest{}, " (recon reads videos)");
  const int w = r.spec.width, h = r.spec.height, nc = r.spec.channels;
  Field f(w, h);
  float p[3];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = (std::size_t(y) * w + x) * nc;
      for (int c = 0; c < std::min(nc, 3); ++c)
        p[c] = r.u8.empty() ? r.f32[i + c] : float(r.u8[i + c]) / 255.0f;
      f(x, y) = brightness(p, nc);
    }
  return f;
}

}  // namespace

Field read_grey_image(const fs::path& path) {
  check_input_file(path, "an image");  // not a device or a pipe (docs/reliability.md)
  // By content: PNG and EXR without OpenImageIO (the hot paths: flow and sfs frames). A file
  // named .png or .exr that is neither is refused here too, without loading the module.
  const std::string ext = lower_extension(path);
  Field f;
  if (has_png_signature(path))
    f = grey_from_png(path);
  else if (has_exr_magic(path))
    f = grey_from_exr(path);
  else if (ext == ".png" || ext == ".exr")
    throw Error(path.string() + ": not a readable image");
  else
    f = grey_from_media(path);
  // Float images (EXR, TIFF...) may hold NaN or Inf: refused, the pixel named.
  const auto bad = first_non_finite(f);
  if (bad >= 0)
    throw Error(path.string() + ": non-finite value at pixel (" + std::to_string(bad % f.width()) +
                "," + std::to_string(bad / f.width()) + ")");
  return f;
}

void write_rgb_image(const fs::path& path, const RgbImage& img) {
  AtomicFile out(path);
  if (lower_extension(path) == ".png") {
    write_png_file(out.temp(), img.width, img.height, 3, 8, img.pixels.data(), {}, path);
  } else {
    const media::Module& m = media::module(("to write " + path.string()).c_str());
    media::ImageSpec spec;
    spec.width = img.width;
    spec.height = img.height;
    spec.channels = 3;
    spec.type = media::PixelType::UInt8;
    const media::WriteResult r =
        m.write_image(out.temp().string(), spec, media::PixelType::UInt8, img.pixels.data());
    if (r.status == media::WriteStatus::UnknownFormat)
      throw Error(path.string() + ": unknown image format (extension)");
    if (r.status != media::WriteStatus::Ok)
      throw Error(path.string() + ": cannot write image (" + r.message + ")");
  }
  out.commit();
}

void write_float_exr(const fs::path& path, const Field& f, const char* channel) {
  AtomicFile out(path);
  try {
    write_exr(out.temp(), {{channel, &f, ChannelType::Float}});
  } catch (const Error&) {  // names the temporary: name the output instead
    throw Error(path.string() + ": cannot write EXR");
  }
  out.commit();
}

}  // namespace wc
