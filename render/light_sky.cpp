// The sky gradient (the environment when environment.hdri is not set).
// Scene keys (environment):
//   sky_zenith   radiance straight up ([0.25, 0.45, 0.85])
//   sky_horizon  radiance at the horizon ([0.75, 0.85, 0.95])
// L(w) = horizon + (zenith - horizon) * w.z for w.z >= 0 (linear in the elevation's sine).
// Below the horizon the radiance stays the horizon colour: the sky continues under the
// horizon as a uniform band, so with zenith = horizon the environment is uniform over the whole
// sphere (the white furnace), and a scene without ground sees a plausible lower half. In a
// scene with ground the bed hides it.
// Sampling: half of the samples cosine-weighted about +z, half uniform over the sphere (every
// direction with radiance has density > 0): pdf = 0.5 max(0, w.z) / pi + 0.5 / (4 pi).
#include <algorithm>
#include <cmath>

#include "render/lights.h"
#include "render/sampler.h"

namespace wc {
namespace {

class Sky final : public Light {
 public:
  Sky(const Rgb& zenith, const Rgb& horizon) : zenith_(zenith), horizon_(horizon) {}

  LightSample sample(const Vec3f& p, Vec2f u) const override {
    (void)p;
    LightSample s;
    if (u.x < 0.5f) {
      s.wi = sample_cosine_hemisphere({u.x * 2.f, u.y});
    } else {
      // Uniform sphere: z uniform in [-1, 1], phi uniform.
      const float z = 1.f - 2.f * ((u.x - 0.5f) * 2.f);
      const float r = std::sqrt(std::max(0.f, 1.f - z * z));
      const float phi = 2.f * kPi * u.y;
      s.wi = {r * std::cos(phi), r * std::sin(phi), z};
    }
    s.wi = normalize(s.wi);
    s.L = eval_escaped(s.wi);
    s.pdf = pdf(s.wi);
    return s;
  }
  Rgb eval_escaped(const Vec3f& wi) const override {
    return horizon_ + (zenith_ - horizon_) * std::clamp(wi.z, 0.f, 1.f);
  }
  float pdf(const Vec3f& wi) const override {
    return 0.5f * std::max(0.f, wi.z) * kInvPi + 0.5f / (4.f * kPi);
  }
  bool is_delta() const override { return false; }
  // 2 pi times the sphere's mean radiance (in a uniform environment: the irradiance on the two
  // sides of a plane together). The upper half averages (horizon + zenith) / 2 over solid
  // angle, the lower is horizon: the sphere's mean is (3 horizon + zenith) / 4.
  float power() const override {
    const Rgb mean = (horizon_ * 3.f + zenith_) * 0.25f;
    return 2.f * kPi * luminance(mean);
  }

 private:
  Rgb zenith_, horizon_;
};

}  // namespace

std::unique_ptr<Light> make_sky(const Rgb& zenith, const Rgb& horizon) {
  return std::make_unique<Sky>(zenith, horizon);
}

}  // namespace wc
