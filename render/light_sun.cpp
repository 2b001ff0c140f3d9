// The sun: a distant disc of uniform radiance (Mitsuba 3 directional.cpp, with an apparent
// size), sampled as a uniform cone of directions.
// Scene keys (lights[i] with type "sun"):
//   direction  the way its light travels ([-0.3, -0.5, -1]); the sun is at -direction
//   intensity  x color: the IRRADIANCE E on a surface facing the sun, so a Lambertian plane of
//              albedo a tilted theta from the sun reflects a E cos(theta) / pi
//   angle      apparent diameter in degrees (0.5): a cone of half-angle angle/2 with radiance
//              E / (pi sin^2(angle/2)), whose projected solid angle is pi sin^2(angle/2);
//              0: a delta light (sample() returns E with the selection probability alone)
#include <cmath>

#include "author/scene.h"
#include "render/lights.h"
#include "render/sampler.h"

namespace wc {
namespace {

class Sun final : public Light {
 public:
  Sun(const Vec3f& direction, const Rgb& irradiance, float angle_deg)
      : to_sun_(normalize(-direction)), frame_(to_sun_), irradiance_(irradiance) {
    const double half = 0.5 * double(angle_deg) * 3.14159265358979323846 / 180.0;
    delta_ = !(half > 0);
    if (!delta_) {
      const double s = std::sin(half);
      cos_max_ = float(std::cos(half));
      solid_angle_ = float(4.0 * 3.14159265358979323846 * std::pow(std::sin(0.5 * half), 2));
      radiance_ = irradiance * float(1.0 / (3.14159265358979323846 * s * s));
    }
  }

  LightSample sample(const Vec3f& p, Vec2f u) const override {
    (void)p;
    LightSample s;
    if (delta_) {
      s.wi = to_sun_;
      s.L = irradiance_;
      s.pdf = 1.f;
      s.delta = true;
      return s;
    }
    s.wi = normalize(frame_.to_world(sample_uniform_cone(u, cos_max_)), to_sun_);
    s.L = radiance_;
    s.pdf = 1.f / solid_angle_;
    return s;
  }

  Rgb eval_escaped(const Vec3f& wi) const override {
    if (delta_ || dot(wi, to_sun_) < cos_max_) return {};
    return radiance_;
  }
  float pdf(const Vec3f& wi) const override {
    if (delta_ || dot(wi, to_sun_) < cos_max_) return 0.f;
    return 1.f / solid_angle_;
  }
  bool is_compact() const override { return true; }
  bool is_delta() const override { return delta_; }
  float power() const override { return luminance(irradiance_); }

 private:
  Vec3f to_sun_;
  ShadingFrame frame_;
  Rgb irradiance_, radiance_;
  float cos_max_ = 1.f;
  float solid_angle_ = 0.f;  // 2 pi (1 - cos_max), computed as 4 pi sin^2(half / 2)
  bool delta_ = true;
};

}  // namespace

std::unique_ptr<Light> make_sun(const Vec3f& direction, const Rgb& irradiance, float angle_deg) {
  return std::make_unique<Sun>(direction, irradiance, angle_deg);
}

// lights[i] of type "sun" (light_set.cpp's table): its keys as author/scene.cpp read them.
std::unique_ptr<Light> make_light_sun(const LightSettings& l, const Scene& scene) {
  (void)scene;
  return make_sun(Vec3f(l.direction), Rgb(l.color) * float(l.intensity), float(l.angle_deg));
}

}  // namespace wc
