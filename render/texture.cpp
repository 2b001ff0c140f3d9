// Image textures through OpenImageIO (OBJ map_Kd, the environment HDRI).
// Decoding: 8- and 16-bit integer images are sRGB-encoded (the transfer curve of IEC
// 61966-2-1 is inverted per channel) unless the file declares itself linear
// (oiio:ColorSpace "linear"); float/half images (EXR, HDR, float TIFF) are linear already.
// One channel is grey, two are grey + alpha, three or more RGB(A); alpha is ignored. A
// non-finite texel is an error; negative values are clamped to 0.
// Lookup: texel centres at ((x + 0.5) / w, 1 - (y + 0.5) / h), bilinear, s wraps (u), t clamps.
#include "render/texture.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <string>
#include <system_error>

#include "core/error.h"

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

std::unique_ptr<OIIO::ImageInput> open_image(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw Error(file.string() + ": no such file");
  if (std::filesystem::is_directory(file, ec))
    throw Error(file.string() + ": is a folder, expected an image");
  // Created unopened first so a movie is refused before OpenImageIO's FFmpeg reader opens it
  // (as core/image_io.cpp does).
  auto in = OIIO::ImageInput::create(file.string(), /*do_open=*/false);
  if (!in) {
    OIIO::geterror();
    throw Error(file.string() + ": not a readable image");
  }
  const std::string format = lower(in->format_name());
  if (format.find("ffmpeg") != std::string::npos || format.find("movie") != std::string::npos)
    throw Error(file.string() + ": is a video, expected an image");
  OIIO::ImageSpec opened;
  if (!in->open(file.string(), opened)) {
    in->geterror();
    OIIO::geterror();
    throw Error(file.string() + ": not a readable image");
  }
  return in;
}

}  // namespace

Texture::Texture(int w, int h, std::vector<Rgb> texels) : w_(w), h_(h), texels_(std::move(texels)) {
  if (w <= 0 || h <= 0 || texels_.size() != std::size_t(w) * std::size_t(h))
    throw Error("texture: " + std::to_string(w) + "x" + std::to_string(h) + " with " +
                std::to_string(texels_.size()) + " texels");
}

Texture::Texture(const std::filesystem::path& file) {
  auto in = open_image(file);
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, nc = spec.nchannels;
  if (w <= 0 || h <= 0 || nc <= 0 || (long long)w * h > (1ll << 28))
    throw Error(file.string() + ": unreasonable image size");
  const auto base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
  const bool integer = base == OIIO::TypeDesc::UINT8 || base == OIIO::TypeDesc::UINT16 ||
                       base == OIIO::TypeDesc::INT8 || base == OIIO::TypeDesc::INT16;
  const std::string space = lower(spec.get_string_attribute("oiio:ColorSpace"));
  const bool srgb = integer && space.find("linear") == std::string::npos;
  std::vector<float> buf(std::size_t(w) * h * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, buf.data())) {
    in->geterror();
    throw Error(file.string() + ": truncated or corrupt image");
  }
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
