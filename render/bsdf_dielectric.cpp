// The smooth dielectric interface: the water surface (pbrt-v4 DielectricBxDF, Mitsuba 3
// dielectric.cpp, with the roughness left out).
//   eta: ior inside / ior outside (scene key environment.water_ior, outside is air, 1). The
//        inside is the side opposite sp.ng: the water mesh's winding faces out of the water.
// A ray meeting the interface reflects with the exact unpolarised Fresnel reflectance F
// (fresnel_dielectric) and refracts (Snell) otherwise; which one is chosen with probability
// F, so the weight of either branch is 1 before the radiance scaling below. Past the critical
// angle (leaving the water) F = 1: total internal reflection.
//
// Convention: the integrator transports RADIANCE (pbrt-v4 TransportMode::Radiance). Radiance
// is not invariant under refraction: L / n^2 is (the n-squared law), so a refracted sample's
// weight is (1 - F) / (1 - F) * 1 / eta_rel^2, eta_rel = n_transmitted / n_incident along
// the path (camera to light): a camera path entering the water is weighted 1 / 1.333^2, one
// leaving it 1.333^2, and a path that enters and leaves again is unchanged. Consequences the
// physics tests pin down: a white Lambertian bed under water, seen from the air, has
// radiance T_in T_out a E / (pi n^2) (ocean optics' t / n^2 factor, ~0.54); and an
// environment reached by a path still inside the water (a half-space with ground: false) is
// an emitter immersed in the water, whose radiance there is n^2 times its radiance in air
// (the equilibrium of a white furnace), which the integrator applies when it looks up the
// environment from inside.
// Scene keys: environment.water_ior (read by the integrator/geometry, passed as eta).
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/bsdf.h"

namespace wc {

float fresnel_dielectric(float cos_i, float eta) {
  cos_i = std::clamp(cos_i, -1.f, 1.f);
  if (cos_i < 0.f) {  // arriving from the other side: the relative index inverts
    eta = 1.f / eta;
    cos_i = -cos_i;
  }
  const float sin2_i = 1.f - cos_i * cos_i;
  const float sin2_t = sin2_i / (eta * eta);
  if (sin2_t >= 1.f) return 1.f;
  const float cos_t = std::sqrt(std::max(0.f, 1.f - sin2_t));
  const float r_parl = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  const float r_perp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5f * (r_parl * r_parl + r_perp * r_perp);
}

namespace {

class Dielectric final : public Bsdf {
 public:
  explicit Dielectric(float eta) : eta_(eta) {
    if (!(eta > 0.f) || !std::isfinite(eta)) throw Error("environment.water_ior: must be > 0");
  }

  Rgb f(const Vec3f&, const Vec3f&, const SurfacePoint&) const override { return {}; }
  float pdf(const Vec3f&, const Vec3f&, const SurfacePoint&) const override { return 0.f; }
  bool is_specular() const override { return true; }
  Rgb albedo(const SurfacePoint&) const override { return {1.f, 1.f, 1.f}; }

  BsdfSample sample(const Vec3f& wo, const SurfacePoint& sp, float uc, Vec2f) const override {
    BsdfSample s;
    s.specular = true;
    const float cg = dot(wo, sp.ng);
    if (cg == 0.f) return s;
    const bool outside = cg > 0.f;
    // The normal on wo's side; the geometric one where the shading normal disagrees.
    Vec3f n = outside ? sp.n : -sp.n;
    if (dot(wo, n) <= 0.f) n = outside ? sp.ng : -sp.ng;
    const float c = dot(wo, n);
    const float eta = outside ? eta_ : 1.f / eta_;  // n_transmitted / n_incident
    const float fr = fresnel_dielectric(c, eta);
    if (uc < fr) {
      s.wi = normalize(n * (2.f * c) - wo, n);
      if (dot(s.wi, sp.ng) * cg <= 0.f) return s;  // reflected below the true surface
      s.pdf = fr;
      s.weight = {1.f, 1.f, 1.f};
      s.valid = true;
      return s;
    }
    const float sin2_t = (1.f - c * c) / (eta * eta);
    const float cos_t = std::sqrt(std::max(0.f, 1.f - sin2_t));
    s.wi = normalize(-wo / eta + n * (c / eta - cos_t), -n);
    if (dot(s.wi, sp.ng) * cg >= 0.f) return s;  // refracted to wo's side of the surface
    s.pdf = 1.f - fr;
    const float scale = 1.f / (eta * eta);
    s.weight = {scale, scale, scale};
    s.transmitted = true;
    s.valid = true;
    return s;
  }

 private:
  float eta_;
};

}  // namespace

std::unique_ptr<Bsdf> make_dielectric(float eta) {
  return std::make_unique<Dielectric>(eta);
}

}  // namespace wc
