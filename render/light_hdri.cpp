// A lat-long (equirectangular) environment map, importance sampled (pbrt-v4
// ImageInfiniteLight, with the equal-area fix-up done by the sin(theta) factor instead).
// Scene keys (environment):
//   hdri           the image (any format OpenImageIO reads; EXR/HDR linear, 8-bit sRGB)
//   hdri_strength  radiance scale (1)
//   hdri_rotation  degrees about +z (0), counter-clockwise seen from above
// Mapping (Blender's): the image's top row is the zenith (+z), its bottom the nadir; its
// centre column looks along +x (rotated by hdri_rotation), u growing clockwise seen from
// above: u = 0.5 - phi / 2 pi with phi = atan2(y, x) - rotation, v = 1 - theta / pi.
// Sampling: a 2-D piecewise-constant distribution over the image's cells (marginal over rows,
// conditional in the row), each cell weighted by the exact mean of the bilinear lookup over
// it (so no direction with radiance has density 0) times sin(theta) at the cell's centre;
// density in solid angle pdf(x, y) / (2 pi^2 sin theta), the same in sample() and pdf().
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "render/distribution.h"
#include "render/lights.h"
#include "render/texture.h"

namespace wc {
namespace {

constexpr double kPiD = std::numbers::pi;

// The mean of the bilinear lookup over every texel's cell: the kernel (1/8, 3/4, 1/8) in
// each axis, wrapping in x and clamping in y like Texture::lookup; as luminance.
std::vector<float> cell_means(const Texture& t) {
  const int w = t.width(), h = t.height();
  constexpr float k[3] = {0.125f, 0.75f, 0.125f};
  std::vector<float> lum(std::size_t(w) * h), out(lum.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      lum[std::size_t(y) * w + x] = std::max(0.f, luminance(t.texel(x, y)));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0.f;
      for (int j = -1; j <= 1; ++j) {
        const int yy = std::clamp(y + j, 0, h - 1);
        for (int i = -1; i <= 1; ++i) {
          const int xx = ((x + i) % w + w) % w;
          s += k[j + 1] * k[i + 1] * lum[std::size_t(yy) * w + xx];
        }
      }
      out[std::size_t(y) * w + x] = s;
    }
  return out;
}

class Hdri final : public Light {
 public:
  Hdri(std::shared_ptr<const Texture> map, float strength, float rotation_deg)
      : map_(std::move(map)),
        strength_(strength),
        rotation_(double(rotation_deg) * kPiD / 180.0),
        dist_(map_->width(), map_->height(), weights()) {}

  LightSample sample(const Vec3f& p, Vec2f u) const override {
    (void)p;
    LightSample s;
    float pdf_xy = 0.f;
    const Vec2f xy = dist_.sample(u, &pdf_xy);
    if (!(pdf_xy > 0.f)) return s;
    // In double, so that to_uv(wi) finds the same point (and cell) again.
    const double theta = double(xy.y) * kPiD, phi = (0.5 - double(xy.x)) * 2.0 * kPiD + rotation_;
    const double sin_t = std::sin(theta);
    if (!(sin_t > 0.0)) return s;
    s.wi = {float(sin_t * std::cos(phi)), float(sin_t * std::sin(phi)), float(std::cos(theta))};
    s.L = map_->lookup({xy.x, 1.f - xy.y}) * strength_;
    s.pdf = float(double(pdf_xy) / (2.0 * kPiD * kPiD * sin_t));
    return s;
  }

  Rgb eval_escaped(const Vec3f& wi) const override { return map_->lookup(to_uv(wi)) * strength_; }
  float pdf(const Vec3f& wi) const override {
    const Vec2f uv = to_uv(wi);
    const double sin_t = std::hypot(double(wi.x), double(wi.y)) / length(Vec3d(wi));
    if (!(sin_t > 0.0)) return 0.f;
    return float(double(dist_.pdf({uv.x, 1.f - uv.y})) / (2.0 * kPiD * kPiD * sin_t));
  }
  bool is_delta() const override { return false; }
  // 2 pi times the mean radiance over the sphere (as the sky's).
  float power() const override { return power_; }

 private:
  Vec2f to_uv(const Vec3f& wi) const {
    const double x = wi.x, y = wi.y, z = wi.z;
    const double theta = std::atan2(std::hypot(x, y), z);
    double u = 0.5 - (std::atan2(y, x) - rotation_) / (2.0 * kPiD);
    u -= std::floor(u);
    return {float(std::min(u, 0x1.fffffffffffffp-1)), float(1.0 - theta / kPiD)};
  }

  std::vector<float> weights() {
    const int w = map_->width(), h = map_->height();
    std::vector<float> m = cell_means(*map_);
    double sum = 0;  // of mean radiance x solid angle, for power()
    for (int y = 0; y < h; ++y) {
      const double t0 = kPi * double(y) / h, t1 = kPi * double(y + 1) / h;
      const double omega = (2.0 * kPi / w) * (std::cos(t0) - std::cos(t1));
      const float sin_c = float(std::sin(0.5 * (t0 + t1)));
      for (int x = 0; x < w; ++x) {
        float& c = m[std::size_t(y) * w + x];
        sum += double(c) * omega;
        c *= sin_c;
      }
    }
    power_ = float(2.0 * kPi * double(strength_) * sum / (4.0 * kPi));
    return m;
  }

  std::shared_ptr<const Texture> map_;
  float strength_;
  double rotation_;
  float power_ = 0.f;
  Distribution2D dist_;
};

}  // namespace

std::unique_ptr<Light> make_hdri(std::shared_ptr<const Texture> map, float strength,
                                 float rotation_deg) {
  if (!map) throw Error("environment.hdri: no image");
  return std::make_unique<Hdri>(std::move(map), strength, rotation_deg);
}

}  // namespace wc
