// Image textures through OpenImageIO in the media module (OBJ map_Kd, the environment HDRI).
// Decoding: 8- and 16-bit integer images are sRGB-encoded (the transfer curve of IEC
// 61966-2-1 is inverted per channel) unless the file declares itself linear
// (oiio:ColorSpace "linear"); float/half images (EXR, HDR, float TIFF) are linear already.
// One channel is grey, two are grey + alpha, three or more RGB(A); alpha is ignored. A
// non-finite texel is an error; negative values are clamped to 0.
// Lookup: texel centres at ((x + 0.5) / w, 1 - (y + 0.5) / h), bilinear, s wraps (u), t clamps.
#include "render/texture.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <string>
#include <system_error>

#include "core/error.h"
#include "core/input_file.h"
#include "core/field.h"
#include "core/media.h"

namespace wc {
namespace {

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// The file's samples as floats, through OpenImageIO in the media module (core/media.h).
// A movie is refused before OpenImageIO's FFmpeg reader opens it (as core/image_io.cpp does).
media::ImageRead read_texels(const std::filesystem::path& file) {
  check_input_file(file, "an image");  // not a device or a pipe (docs/reliability.md)
  media::ReadRequest request;
  request.keep_8bit = false;
  request.attributes = {"oiio:ColorSpace"};
  return media::read_image_file(file.string(), request);
}

}  // namespace

Texture::Texture(int w, int h, std::vector<Rgb> texels) : w_(w), h_(h), texels_(std::move(texels)) {
  if (w <= 0 || h <= 0 || texels_.size() != std::size_t(w) * std::size_t(h))
    throw Error("texture: " + size_text(w, h) + " with " + std::to_string(texels_.size()) +
                " texels");
}

Texture::Texture(const std::filesystem::path& file) {
  const media::ImageRead img = read_texels(file);
  const int w = img.spec.width, h = img.spec.height, nc = img.spec.channels;
  const media::PixelType t = img.spec.type;
  const bool integer = t == media::PixelType::UInt8 || t == media::PixelType::UInt16 ||
                       t == media::PixelType::Int8 || t == media::PixelType::Int16;
  const std::string space = lower(img.spec.attribute("oiio:ColorSpace"));
  const bool srgb = integer && space.find("linear") == std::string::npos;
  const std::vector<float>& buf = img.f32;
  w_ = w;
  h_ = h;
  texels_.resize(std::size_t(w) * h);
  for (std::size_t i = 0; i < texels_.size(); ++i) {
    const float* p = &buf[i * nc];
    float c[3] = {p[0], nc >= 3 ? p[1] : p[0], nc >= 3 ? p[2] : p[0]};
    for (float& v : c) {
      if (!std::isfinite(v))
        throw Error(file.string() + ": non-finite value at pixel (" + std::to_string(i % w) + "," +
                    std::to_string(i / w) + ")");
      v = std::max(v, 0.f);
      if (srgb) v = srgb_to_linear(v);
    }
    texels_[i] = {c[0], c[1], c[2]};
  }
}

Rgb Texture::lookup(Vec2f uv) const {
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return texels_[0];
  // Continuous texel coordinates, texel centres at integers.
  // x is reduced modulo the width (s wraps) and y clamped, so any finite uv is in range.
  const float x = std::fmod(uv.x * float(w_) - 0.5f, float(w_));
  const float y = std::clamp((1.f - uv.y) * float(h_) - 0.5f, -1.f, float(h_));
  const float fx = std::floor(x), fy = std::floor(y);
  const float ax = x - fx, ay = y - fy;
  auto wrap = [&](long long i) { return int(((i % w_) + w_) % w_); };
  auto clampy = [&](long long j) { return int(std::clamp<long long>(j, 0, h_ - 1)); };
  const auto ix = (long long)fx, iy = (long long)fy;
  const int x0 = wrap(ix), x1 = wrap(ix + 1);
  const int y0 = clampy(iy), y1 = clampy(iy + 1);
  const Rgb top = texel(x0, y0) * (1.f - ax) + texel(x1, y0) * ax;
  const Rgb bottom = texel(x0, y1) * (1.f - ax) + texel(x1, y1) * ax;
  return top * (1.f - ay) + bottom * ay;
}

}  // namespace wc
