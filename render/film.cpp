// The film, its pixel filter, tone mapping and image output (see film.h).
#include "render/film.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/media.h"

namespace wc {

namespace fs = std::filesystem;

namespace {
constexpr float kHalfMax = 65504.0f;  // the largest finite half float
}  // namespace

Film::Film(int width, int height) : w_(width), h_(height) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  beauty.assign(n, {});
  alpha.assign(n, 1.f);
  z.assign(n, kNoHitZ);
  normal.assign(n, {});
  albedo.assign(n, {});
  foam.assign(n, 0.f);
  motion.assign(n, {});
}

namespace {
constexpr int kBins = 512;
constexpr int kGuide = 1024;  // a power of two: g / kGuide is exact
}  // namespace

FilterSampler::FilterSampler(PixelFilter f, float radius)
    : f_(f), radius_(f == PixelFilter::Box ? 0.5f : radius) {
  cdf_.assign(kBins + 1, 0.f);
  double acc = 0;
  for (int i = 0; i < kBins; ++i) {
    const float x = -radius_ + (float(i) + 0.5f) * 2.f * radius_ / kBins;
    acc += std::max(0.f, eval(x));
    cdf_[std::size_t(i) + 1] = float(acc);
  }
  for (float& c : cdf_) c = float(c / acc);
  guide_.resize(kGuide);
  for (int g = 0; g < kGuide; ++g)
    guide_[std::size_t(g)] =
        int(std::upper_bound(cdf_.begin(), cdf_.end(), float(g) / float(kGuide)) - cdf_.begin());
}

float FilterSampler::eval(float x) const {
  if (std::fabs(x) > radius_) return 0.f;
  switch (f_) {
    case PixelFilter::Box:
      return 1.f;
    case PixelFilter::Gaussian: {  // sigma = radius / 3, shifted to 0 at the radius (pbrt-v4)
      const float s = radius_ / 3.f;
      return std::exp(-x * x / (2 * s * s)) - std::exp(-radius_ * radius_ / (2 * s * s));
    }
    case PixelFilter::BlackmanHarris: {  // the 4-term window over [-radius, radius]
      const float t = 2.f * kPi * (x + radius_) / (2.f * radius_);
      return 0.35875f - 0.48829f * std::cos(t) + 0.14128f * std::cos(2 * t) -
             0.01168f * std::cos(3 * t);
    }
  }
  return 0.f;
}

float FilterSampler::sample(float u) const {
  // The first cdf_ entry above u (std::upper_bound), searched from the guide's start: the
  // entries before it are <= g / kGuide <= u.
  int k = kBins + 1;
  if (u >= 0.f && u < 1.f) {
    k = guide_[std::size_t(u * float(kGuide))];
    while (k <= kBins && cdf_[std::size_t(k)] <= u) ++k;
  } else {
    k = int(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin());
  }
  const int i = std::clamp(k - 1, 0, kBins - 1);
  const float c0 = cdf_[std::size_t(i)], c1 = cdf_[std::size_t(i) + 1];
  const float a = c1 > c0 ? (u - c0) / (c1 - c0) : 0.5f;
  return -radius_ + (float(i) + std::clamp(a, 0.f, 1.f)) * 2.f * radius_ / kBins;
}

float view_transform(float x, ViewTransform v) {
  if (!(x > 0.f)) return 0.f;  // also NaN
  if (v == ViewTransform::Standard) return std::min(x, 1.f);
  // Filmic: the ACES filmic tone curve fitted by Narkowicz (2015), input scaled by 0.6.
  const float a = 0.6f * x;
  return std::clamp(a * (2.51f * a + 0.03f) / (a * (2.43f * a + 0.59f) + 0.14f), 0.f, 1.f);
}

float srgb_encode(float x) {
  if (!(x > 0.f)) return 0.f;
  if (x >= 1.f) return 1.f;  // exactly (the formula gives 1 - 6e-8 in floats)
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
}

std::uint8_t dither_8bit(float v, int x, int y, int c, std::uint64_t seed) {
  std::uint64_t h =
      seed * 0x9E3779B97F4A7C15ull ^ (std::uint64_t(std::uint32_t(x)) << 32 | std::uint32_t(y));
  h ^= std::uint64_t(c) * 0xD1B54A32D192ED03ull;
  auto mix = [](std::uint64_t z) {  // splitmix64's finaliser
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const std::uint64_t r = mix(h);
  const float u1 = float(r >> 40) / float(1 << 24),
              u2 = float((r >> 16) & 0xFFFFFF) / float(1 << 24);
  const float code = std::clamp(v, 0.f, 1.f) * 255.f;
  if (code <= 0.f || code >= 255.f) return std::uint8_t(code);  // black and white stay exact
  const float q = code + (u1 + u2 - 1.f);
  return std::uint8_t(std::clamp(std::lround(q), 0l, 255l));
}

namespace {
std::string lower_extension(const fs::path& file) {
  std::string e = file.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return e;
}
}  // namespace

bool film_extension_ok(const fs::path& file) {
  const std::string e = lower_extension(file);
  return e == ".exr" || e == ".png" || e == ".tif" || e == ".tiff" || e == ".jpg" || e == ".jpeg";
}

bool film_is_exr(const fs::path& file) {
  return lower_extension(file) == ".exr";
}

namespace {

bool is_jpeg(const fs::path& file) {
  const std::string e = lower_extension(file);
  return e == ".jpg" || e == ".jpeg";
}

void add_metadata(const Film& film, media::ImageSpec& spec) {
  for (const auto& [k, v] : film.metadata) spec.attributes.emplace_back(k, v);
  const auto it = film.metadata.find("watercast:settings");
  if (it != film.metadata.end())
    spec.attributes.emplace_back("ImageDescription", "watercast settings " + it->second);
}

// Through OpenImageIO in the media module (core/media.h), loaded on the first image written.
void write_image(const fs::path& file, const media::ImageSpec& spec, media::PixelType type,
                 const void* data) {
  AtomicFile af(file);
  const media::WriteResult r = media::module(("to write " + file.string()).c_str())
                                   .write_image(af.temp().string(), spec, type, data);
  if (r.status == media::WriteStatus::UnknownFormat)
    throw Error(file.string() + ": cannot write this format (" + r.message + ")");
  if (r.status != media::WriteStatus::Ok) throw Error(file.string() + ": " + r.message);
  af.commit();
}

media::ImageSpec image_spec(int w, int h, int channels, media::PixelType type) {
  media::ImageSpec s;
  s.width = w;
  s.height = h;
  s.channels = channels;
  s.type = type;
  return s;
}

}  // namespace

void write_film(const Film& film, const fs::path& file, const OutputOptions& opt) {
  if (!film_extension_ok(file))
    throw Error(file.string() + ": unknown image type (.exr, .png, .tif, .tiff, .jpg, .jpeg)");
  const int W = film.width(), H = film.height();
  const std::size_t n = std::size_t(W) * std::size_t(H);
  if (film_is_exr(file)) {  // through OpenEXR (film_exr.cpp): OpenImageIO stays unloaded
    AtomicFile af(file);
    // Half floats end at 65504: a brighter sample would be written as Inf. Clamped to it,
    // with a warning naming the file (docs/reliability.md "Half-float EXRs").
    std::optional<Film> clamped;
    if (opt.exr_half) {
      std::size_t over = 0;
      const auto big = [](float v) { return std::fabs(v) > kHalfMax; };  // Inf too, not NaN
      for (const Rgb& c : film.beauty) over += big(c.x) || big(c.y) || big(c.z);
      if (over > 0) {
        clamped = film;
        for (Rgb& c : clamped->beauty)
          for (float* v : {&c.x, &c.y, &c.z})
            if (!std::isnan(*v)) *v = std::clamp(*v, -kHalfMax, kHalfMax);
        std::fprintf(stderr,
                     "watercast: warning: %s: %zu pixel(s) brighter than the half-float maximum "
                     "(65504), clamped to it (exr_half: false keeps them)\n",
                     file.c_str(), over);
      }
    }
    try {
      write_film_exr(clamped ? *clamped : film, af.temp(), opt.exr_half);
    } catch (const Error& e) {  // named after the image, not its temporary
      throw Error(file.string() + ": " + e.what());
    }
    af.commit();
    return;
  }
  const float gain = float(std::exp2(opt.exposure));
  // A transparent film keeps its alpha in PNG and TIFF (JPEG has none: the premultiplied
  // colour is the image over black). 8-bit files hold straight (unassociated) colour, the
  // PNG convention: the premultiplied beauty is divided by alpha before the view transform.
  const bool with_alpha = film.transparent && !is_jpeg(file);
  const int C = with_alpha ? 4 : 3;
  std::vector<std::uint8_t> px(n * std::size_t(C));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = film.index(x, y);
      const float a = std::clamp(film.alpha[i], 0.f, 1.f);
      const float un = with_alpha && a > 0.f ? 1.f / a : 1.f;
      const Rgb& b = film.beauty[i];
      const float c[3] = {b.x * un, b.y * un, b.z * un};
      for (int k = 0; k < 3; ++k) {
        const float v = opt.display_referred
                            ? std::clamp(std::isfinite(c[k]) ? c[k] : 0.f, 0.f, 1.f)
                            : srgb_encode(view_transform(c[k] * gain, opt.view));
        px[i * std::size_t(C) + std::size_t(k)] = dither_8bit(v, x, y, k, opt.dither_seed);
      }
      if (with_alpha) px[i * 4 + 3] = std::uint8_t(std::lround(a * 255.f));
    }
  media::ImageSpec spec = image_spec(W, H, C, media::PixelType::UInt8);
  spec.attributes.emplace_back("oiio:ColorSpace", "sRGB");
  if (with_alpha) {
    spec.alpha_channel = 3;
    spec.unassociated_alpha = true;  // written as it is, not un-premultiplied
  }
  add_metadata(film, spec);
  write_image(file, spec, media::PixelType::UInt8, px.data());
}

std::string read_settings_hash(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return "";
  if (film_is_exr(file)) return read_exr_settings_hash(file);
  media::ReadRequest request;
  request.attributes = {"watercast:settings", "ImageDescription"};
  // A file whose pixels cannot all be read (cut short) is not complete: read them all.
  const media::ImageRead r =
      media::module(("to read " + file.string()).c_str()).read_image(file.string(), request);
  if (r.status != media::ReadStatus::Ok) return "";
  std::string h = r.spec.attribute("watercast:settings");
  if (h.empty()) {
    const std::string d = r.spec.attribute("ImageDescription");
    const std::string tag = "watercast settings ";
    if (d.rfind(tag, 0) == 0) h = d.substr(tag.size());
  }
  return h;
}

}  // namespace wc
