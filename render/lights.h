// Light sources (one file each: light_sun.cpp, light_point.cpp, light_sky.cpp,
// light_hdri.cpp) and the set of them a scene has (light_set.cpp). Each file lists the scene
// keys it reads at its top. Every light answers one sample() for next-event estimation; the
// ones a ray can hit by escaping the scene (the sun's cone, the sky, the HDRI) also answer
// eval_escaped() and pdf() so the integrator can weight BSDF-sampled rays by MIS. Caustics
// "manifold" (render/manifold_light.h) samples the compact ones (is_compact) through the surface.
#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "render/rgb.h"

namespace wc {

struct Scene;

struct LightSample {
  Vec3f wi;  // unit direction from the shading point towards the light
  float distance = std::numeric_limits<float>::infinity();  // to the light (inf: at infinity)
  Rgb L;  // radiance arriving along -wi (point light: intensity / distance^2)
  // Solid-angle density of wi: Light::sample's of that light alone (a delta light: 1);
  // LightSet::sample's times the probability of choosing that light.
  float pdf = 0.f;
  bool delta = false;  // point light, or a sun of zero angle: no MIS with BSDF sampling
};

class Light {
 public:
  virtual ~Light() = default;
  // A direction towards the light from p (pdf: this light's alone, no selection).
  virtual LightSample sample(const Vec3f& p, Vec2f u) const = 0;
  // Radiance a ray leaving the scene in direction wi receives from this light (0 for a point).
  virtual Rgb eval_escaped(const Vec3f& wi) const {
    (void)wi;
    return {};
  }
  // Solid-angle density with which sample() picks wi (0 for delta lights).
  virtual float pdf(const Vec3f& wi) const {
    (void)wi;
    return 0.f;
  }
  virtual bool is_delta() const = 0;
  // A light of small extent (a sun, a point): light from it through the water's surface is
  // focused into caustics, and caustics "manifold" connects to it through the surface
  // (render/manifold_light.h); the sky and an HDRI are not.
  virtual bool is_compact() const { return false; }
  // Rough total power weight for light selection (e.g. irradiance for a sun, mean radiance x
  // 4 pi for an environment); must be > 0 for a light that emits anything.
  virtual float power() const = 0;
};

class Texture;

// The lights, one file each (added by r2 beside the interface above; LightSet builds them from
// a Scene, tests and styles may build their own).
// A sun: `direction` is the way its light travels (scene convention); `irradiance` what a
// surface facing it receives; `angle_deg` its apparent diameter (0: a delta light).
std::unique_ptr<Light> make_sun(const Vec3f& direction, const Rgb& irradiance, float angle_deg);
// A point light of radiant intensity `intensity` (radiance-weighted: L = intensity / d^2);
// `reference_distance` only sizes power() (the irradiance at that distance).
std::unique_ptr<Light> make_point(const Vec3f& position, const Rgb& intensity,
                                  float reference_distance = 1.f);
// The sky gradient: radiance `horizon` at the horizon to `zenith` straight up, linear in the
// elevation's sine; below the horizon the horizon colour (render/light_sky.cpp).
std::unique_ptr<Light> make_sky(const Rgb& zenith, const Rgb& horizon);
// A lat-long (equirectangular) environment map times `strength`, turned by `rotation_deg`
// about +z, importance sampled (render/light_hdri.cpp).
std::unique_ptr<Light> make_hdri(std::shared_ptr<const Texture> map, float strength,
                                 float rotation_deg);

// Every light of a scene: scene.lights (sun, point) and the environment (the sky gradient, or
// the HDRI when environment.hdri is set), and THE next-event strategy over them.
class LightSet {
 public:
  // Throws wc::Error naming the file for a missing or unreadable HDRI.
  explicit LightSet(const Scene& scene);
  LightSet(std::vector<std::unique_ptr<Light>> lights);  // tests
  bool empty() const { return lights_.empty(); }
  // THE next-event strategy (pbrt-v4's LightSampler PMF x Light::PDF_Li): at each
  // non-specular vertex every light is sampled once, light i with "probability" (expected
  // samples) strategy_pmf(i) = 1, so NEE produces wi from light i with density
  // strategy_pmf(i) * lights()[i]->pdf(wi) (strategy_pdf). Next-event estimation draws those
  // samples (render/direct_light.cpp, and the lights caustics "manifold" does not connect
  // through the surface, render/manifold_light.cpp), and the integrator weights a BSDF-sampled
  // ray that escapes against the same densities (escaped_mis). (One light chosen by power
  // instead was 4-6x noisier on a sunlit plane under the sky: docs/rendering.md "Integrator".)
  float strategy_pmf(std::size_t i) const {
    (void)i;
    return 1.f;
  }
  float strategy_pdf(std::size_t i, const Vec3f& wi) const {
    return strategy_pmf(i) * lights_[i]->pdf(wi);
  }
  // What a BSDF-sampled ray escaping along wi receives from every light, each weighted by the
  // power heuristic of the BSDF's density `bsdf_pdf` against strategy_pdf (1 after a specular
  // bounce, which NEE cannot produce). compact false: the lights that are not compact only
  // (a path whose reflection off the water caustics "manifold" connects the compact ones
  // through: integrator.cpp).
  // Lights whose bit is set in `leave_out` (light i: bit i) are not counted.
  Rgb escaped_mis(const Vec3f& wi, float bsdf_pdf, bool specular,
                  std::uint64_t leave_out = 0) const;

  // Selection by power (the downwelling estimate, tests): picks one light with u_select in
  // proportion to power() and samples it; pdf includes the selection probability.
  LightSample sample(const Vec3f& p, float u_select, Vec2f u) const;
  // What a ray escaping the scene along wi sees: the sum of every light's eval_escaped().
  Rgb escaped(const Vec3f& wi) const;
  // The density with which sample() (selection by power) would have produced wi.
  float pdf(const Vec3f& wi) const;
  const std::vector<std::unique_ptr<Light>>& lights() const { return lights_; }

 private:
  std::vector<std::unique_ptr<Light>> lights_;
  std::vector<float> cdf_;  // selection by power
};

}  // namespace wc
