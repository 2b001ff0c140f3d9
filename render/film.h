// The film (docs/rendering.md "Film and output"): per pixel the filtered beauty and the AOVs of
// the first hit, written as EXR (beauty R G B A and the layers Z, N.X N.Y N.Z, albedo.R/G/B,
// foam, motion.X motion.Y in Nuke's layer.channel naming; float or half) or as an 8-bit
// PNG/TIFF/JPEG tone mapped to sRGB (exposure, view transform standard|filmic, dithered).
// Every file carries the settings hash in its metadata (`watercast:settings`).
//
// The pixel filter is applied by filter importance sampling (pbrt-v4 film.h): each camera
// sample of pixel (i, j) is placed at an offset drawn from the filter's own distribution, so a
// pixel's value is the plain mean of its own samples — no sample is shared between pixels,
// which keeps images identical whatever the thread count.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "author/render_settings.h"
#include "render/rgb.h"

namespace wc {

inline constexpr float kNoHitZ = 1e10f;  // Z where a camera ray escapes (Blender's value)

class Film {
 public:
  Film() = default;
  Film(int width, int height);
  int width() const { return w_; }
  int height() const { return h_; }
  std::size_t index(int x, int y) const {
    return std::size_t(y) * std::size_t(w_) + std::size_t(x);
  }

  std::vector<Rgb> beauty;    // linear RGB
  std::vector<float> alpha;   // coverage: 1 opaque; with render.transparent_background the
                              // fraction of camera samples that hit geometry (beauty
                              // premultiplied by it)
  std::vector<float> z;       // distance from the camera to the first hit (min over samples)
  std::vector<Vec3f> normal;  // world shading normal of the first hit (mean), facing the camera
  std::vector<Rgb> albedo;    // the first hit's albedo (mean)
  std::vector<float> foam;    // the first hit's foam opacity (mean)
  std::vector<Vec2f> motion;  // screen motion of the first hit, pixels per frame (x right, y down)
  // render.adaptive only (else empty): the samples each pixel took (the EXR's `samples`
  // layer) and the relative standard error of its mean when it stopped (render/adaptive.h).
  std::vector<float> samples, error;
  std::map<std::string, std::string> metadata;  // written as string attributes
  // render.transparent_background: 8-bit files that can (PNG, TIFF) get an alpha channel.
  bool transparent = false;

 private:
  int w_ = 0, h_ = 0;
};

// The filter's 1-D profile (separable) and a tabulated inverse CDF to sample offsets from it.
class FilterSampler {
 public:
  FilterSampler(PixelFilter f, float radius);
  float radius() const { return radius_; }
  float eval(float x) const;    // the 1-D profile (unnormalised)
  float sample(float u) const;  // an offset in [-radius, radius] distributed as eval()

 private:
  PixelFilter f_;
  float radius_;
  std::vector<float> cdf_;  // kBins + 1 entries over [-radius, radius]
  // guide_[g]: upper_bound(cdf_, g / kGuide) - cdf_.begin(), where the search for a u in
  // [g / kGuide, (g + 1) / kGuide) starts (the same bin as a binary search, found in a step or
  // two: the sampler draws it twice per camera sample).
  std::vector<int> guide_;
};

struct OutputOptions {
  double exposure = 0;  // stops
  ViewTransform view = ViewTransform::Standard;
  bool display_referred = false;  // 8-bit: write the values as they are (normals, ramps)
  bool exr_half = false;
  std::uint64_t dither_seed = 0;
};

// Linear scene value (already exposed) -> display value in [0, 1] before the sRGB curve.
float view_transform(float x, ViewTransform v);
// The sRGB transfer function (IEC 61966-2-1) of a display value in [0, 1].
float srgb_encode(float x);
// 8-bit with a deterministic triangular dither of one code value, a function of (x, y, c, seed).
std::uint8_t dither_8bit(float v, int x, int y, int c, std::uint64_t seed);

// Writes the film to `file`, the format by its extension (.exr; .png .tif .tiff .jpg .jpeg),
// atomically (temporary name, rename). Throws wc::Error naming the file.
void write_film(const Film& film, const std::filesystem::path& file, const OutputOptions& opt);
// The `watercast:settings` attribute of an image written by write_film ("" if none or unreadable).
std::string read_settings_hash(const std::filesystem::path& file);
// film_exr.cpp, through OpenEXR (no OpenImageIO): the EXR of write_film, written to `file` as it
// is (not atomic), and the settings hash of an EXR read whole ("" when it is not complete).
void write_film_exr(const Film& film, const std::filesystem::path& file, bool half);
std::string read_exr_settings_hash(const std::filesystem::path& file);
// True when the extension is one write_film knows; when it is .exr (any case).
bool film_extension_ok(const std::filesystem::path& file);
bool film_is_exr(const std::filesystem::path& file);

}  // namespace wc
