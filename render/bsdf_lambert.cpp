// The Lambertian (diffuse) material: f = albedo / pi, two-sided (the lobe is on whichever side
// of the surface the viewer is), cosine-weighted hemisphere sampling (pdf cos / pi). The albedo
// is the constant `albedo` times the texture `map` at the point's uv when there is one.
// Scene keys: none of its own; the set's and objects' `material` (MTL Kd, map_Kd) and
// environment.ground_color become its albedo (render/geometry.cpp).
#include "render/bsdf.h"
#include "render/sampler.h"
#include "render/texture.h"

namespace wc {
namespace {

// The shading normal turned to the side of wo; false when wo grazes the surface or the
// shading and geometric normals disagree about which side wo is on.
bool facing_frame(const Vec3f& wo, const SurfacePoint& sp, Vec3f& n) {
  const float cg = dot(wo, sp.ng), cs = dot(wo, sp.n);
  if (cg == 0.f || cg * cs <= 0.f) return false;
  n = cg > 0.f ? sp.n : -sp.n;
  return true;
}

// wi leaves on the same side as wo, for both the shading and the geometric normal.
bool same_side(const Vec3f& wo, const Vec3f& wi, const SurfacePoint& sp) {
  return dot(wo, sp.ng) * dot(wi, sp.ng) > 0.f && dot(wo, sp.n) * dot(wi, sp.n) > 0.f;
}

class Lambert final : public Bsdf {
 public:
  Lambert(const Rgb& albedo, std::shared_ptr<const Texture> map)
      : albedo_(albedo), map_(std::move(map)) {}

  Rgb albedo(const SurfacePoint& sp) const override {
    return map_ ? albedo_ * map_->lookup(sp.uv) : albedo_;
  }

  Rgb f(const Vec3f& wo, const Vec3f& wi, const SurfacePoint& sp) const override {
    if (!same_side(wo, wi, sp)) return {};
    return albedo(sp) * kInvPi;
  }

  float pdf(const Vec3f& wo, const Vec3f& wi, const SurfacePoint& sp) const override {
    if (!same_side(wo, wi, sp)) return 0.f;
    return std::abs(dot(wi, sp.n)) * kInvPi;
  }

  BsdfSample sample(const Vec3f& wo, const SurfacePoint& sp, float uc, Vec2f u) const override {
    (void)uc;
    BsdfSample s;
    Vec3f n;
    if (!facing_frame(wo, sp, n)) return s;
    const Vec3f local = sample_cosine_hemisphere(u);
    if (local.z <= 0.f) return s;
    s.wi = normalize(ShadingFrame(n).to_world(local), n);
    if (dot(s.wi, sp.ng) * dot(wo, sp.ng) <= 0.f) return s;  // below the true surface
    s.pdf = local.z * kInvPi;
    s.weight = albedo(sp);  // (albedo / pi) * cos / (cos / pi)
    s.valid = true;
    return s;
  }

 private:
  Rgb albedo_;
  std::shared_ptr<const Texture> map_;
};

}  // namespace

std::unique_ptr<Bsdf> make_lambert(const Rgb& albedo, std::shared_ptr<const Texture> map) {
  return std::make_unique<Lambert>(albedo, std::move(map));
}

std::unique_ptr<Bsdf> make_lambert_material(const MaterialSpec& m) {
  return make_lambert(m.color, m.texture);
}

}  // namespace wc
