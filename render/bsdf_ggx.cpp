// A rough specular lobe over a Lambertian base (the set's and objects' glossy materials).
//   specular: GGX / Trowbridge-Reitz microfacets (Walter et al. 2007), alpha = roughness^2
//             (clamped to >= 1e-3), the height-correlated Smith masking-shadowing G2 (Heitz
//             2014), Schlick's Fresnel from the normal-incidence reflectance `specular` (F0):
//               f_s = D(h) G2(wo, wi) F(wo.h) / (4 |cos_o| |cos_i|)
//   diffuse:  albedo / pi scaled by (1 - F(cos_o)) (1 - F(cos_i)) per channel, what the
//             specular Fresnel leaves of the light entering and leaving (symmetric, so the
//             whole BSDF is reciprocal; the white furnace of bsdf_test.cpp checks that the
//             directional albedo stays within [0, 1]).
// Sampling: one of the two lobes with a probability from their Fresnel-weighted albedos, the
// specular by the distribution of visible normals (Heitz 2018), the diffuse cosine-weighted;
// pdf() is the one-sample mixture of both, so sample().weight == f cos / pdf() exactly.
// Two-sided like bsdf_lambert.cpp; no transmission.
// Scene keys: none of its own (a material's albedo, specular colour and roughness come from
// the set's/objects' materials, render/geometry.cpp).
#include <algorithm>
#include <cmath>

#include "render/bsdf.h"
#include "render/sampler.h"
#include "render/texture.h"

namespace wc {
namespace {

Rgb schlick(const Rgb& f0, float c) {
  const float m = std::clamp(1.f - c, 0.f, 1.f);
  const float m5 = (m * m) * (m * m) * m;
  return f0 + (Rgb{1.f, 1.f, 1.f} - f0) * m5;
}

class Ggx final : public Bsdf {
 public:
  Ggx(const Rgb& albedo, const Rgb& specular, float roughness, std::shared_ptr<const Texture> map)
      : albedo_(albedo), f0_(specular), map_(std::move(map)) {
    const float r = std::clamp(roughness, 0.f, 1.f);
    alpha_ = std::max(r * r, 1e-3f);
  }

  Rgb albedo(const SurfacePoint& sp) const override {
    return map_ ? albedo_ * map_->lookup(sp.uv) : albedo_;
  }

  Rgb f(const Vec3f& wo, const Vec3f& wi, const SurfacePoint& sp) const override {
    ShadingFrame fr;
    Vec3f o, i;
    if (!local_pair(wo, wi, sp, fr, o, i)) return {};
    return spec_f(o, i) + diffuse_f(o, i, sp);
  }

  float pdf(const Vec3f& wo, const Vec3f& wi, const SurfacePoint& sp) const override {
    ShadingFrame fr;
    Vec3f o, i;
    if (!local_pair(wo, wi, sp, fr, o, i)) return 0.f;
    const float ps = spec_probability(o, sp);
    return ps * spec_pdf(o, i) + (1.f - ps) * i.z * kInvPi;
  }

  BsdfSample sample(const Vec3f& wo, const SurfacePoint& sp, float uc, Vec2f u) const override {
    BsdfSample s;
    const float cg = dot(wo, sp.ng);
    if (cg == 0.f || cg * dot(wo, sp.n) <= 0.f) return s;
    const ShadingFrame fr(cg > 0.f ? sp.n : -sp.n);
    const Vec3f o = fr.to_local(wo);
    if (o.z <= 0.f) return s;
    const float ps = spec_probability(o, sp);
    Vec3f i;
    if (uc < ps) {
      const Vec3f h = sample_visible_normal(o, u);
      i = h * (2.f * dot(o, h)) - o;
    } else {
      i = sample_cosine_hemisphere(u);
    }
    if (i.z <= 0.f) return s;
    s.wi = normalize(fr.to_world(i), fr.n);
    if (dot(s.wi, sp.ng) * cg <= 0.f) return s;
    s.pdf = ps * spec_pdf(o, i) + (1.f - ps) * i.z * kInvPi;
    if (!(s.pdf > 0.f)) return s;
    s.weight = (spec_f(o, i) + diffuse_f(o, i, sp)) * (i.z / s.pdf);
    s.valid = true;
    return s;
  }

 private:
  // wo, wi in the frame of the shading normal turned towards wo; false unless both are above.
  static bool local_pair(const Vec3f& wo, const Vec3f& wi, const SurfacePoint& sp, ShadingFrame& fr,
                         Vec3f& o, Vec3f& i) {
    const float cg = dot(wo, sp.ng);
    if (cg == 0.f || cg * dot(wi, sp.ng) <= 0.f) return false;
    fr = ShadingFrame(cg > 0.f ? sp.n : -sp.n);
    o = fr.to_local(wo);
    i = fr.to_local(wi);
    return o.z > 0.f && i.z > 0.f;
  }

  float d(const Vec3f& h) const {
    const float a2 = alpha_ * alpha_;
    const float t = h.z * h.z * (a2 - 1.f) + 1.f;
    return a2 / (kPi * t * t);
  }
  float lambda(const Vec3f& w) const {
    const float c2 = w.z * w.z;
    const float tan2 = std::max(0.f, 1.f - c2) / std::max(c2, 1e-12f);
    return 0.5f * (std::sqrt(1.f + alpha_ * alpha_ * tan2) - 1.f);
  }

  Rgb spec_f(const Vec3f& o, const Vec3f& i) const {
    const Vec3f h = normalize(o + i);
    const float g2 = 1.f / (1.f + lambda(o) + lambda(i));
    return schlick(f0_, dot(o, h)) * (d(h) * g2 / (4.f * o.z * i.z));
  }
  Rgb diffuse_f(const Vec3f& o, const Vec3f& i, const SurfacePoint& sp) const {
    return (1.f - schlick(f0_, o.z)) * (1.f - schlick(f0_, i.z)) * albedo(sp) * kInvPi;
  }

  // The visible-normal density D_o(h) = G1(o) max(0, o.h) D(h) / o.z, turned into the density
  // of the reflected direction: / (4 o.h).
  float spec_pdf(const Vec3f& o, const Vec3f& i) const {
    const Vec3f h = normalize(o + i);
    const float oh = dot(o, h);
    if (oh <= 0.f || h.z <= 0.f) return 0.f;
    const float g1 = 1.f / (1.f + lambda(o));
    return g1 * d(h) / (4.f * o.z);
  }

  float spec_probability(const Vec3f& o, const SurfacePoint& sp) const {
    const float fs = luminance(schlick(f0_, o.z));
    const float fd = luminance(albedo(sp)) * (1.f - fs);
    if (fs + fd <= 0.f) return 1.f;
    return std::clamp(fs / (fs + fd), 0.1f, 1.f);
  }

  // Heitz 2018, "Sampling the GGX distribution of visible normals".
  Vec3f sample_visible_normal(const Vec3f& o, Vec2f u) const {
    const Vec3f vh = normalize(Vec3f{alpha_ * o.x, alpha_ * o.y, o.z});
    const float len2 = vh.x * vh.x + vh.y * vh.y;
    const Vec3f t1 = len2 > 0.f ? Vec3f{-vh.y, vh.x, 0.f} / std::sqrt(len2) : Vec3f{1.f, 0.f, 0.f};
    const Vec3f t2 = cross(vh, t1);
    const float r = std::sqrt(u.x), phi = 2.f * kPi * u.y;
    const float p1 = r * std::cos(phi);
    float p2 = r * std::sin(phi);
    const float s = 0.5f * (1.f + vh.z);
    p2 = (1.f - s) * std::sqrt(std::max(0.f, 1.f - p1 * p1)) + s * p2;
    const Vec3f nh = t1 * p1 + t2 * p2 + vh * std::sqrt(std::max(0.f, 1.f - p1 * p1 - p2 * p2));
    return normalize(Vec3f{alpha_ * nh.x, alpha_ * nh.y, std::max(1e-6f, nh.z)});
  }

  Rgb albedo_, f0_;
  float alpha_;
  std::shared_ptr<const Texture> map_;
};

}  // namespace

std::unique_ptr<Bsdf> make_ggx(const Rgb& albedo, const Rgb& specular, float roughness,
                               std::shared_ptr<const Texture> map) {
  return std::make_unique<Ggx>(albedo, specular, roughness, std::move(map));
}

std::unique_ptr<Bsdf> make_ggx_material(const MaterialSpec& m) {
  return make_ggx(m.color, m.specular, m.roughness, m.texture);
}

}  // namespace wc
