// Materials (one file each: bsdf_lambert.cpp, bsdf_ggx.cpp, bsdf_dielectric.cpp; the surfaces'
// table in materials.cpp, the water's dielectric made by World), in world space. f() is the BSDF
// value (not times the cosine); sample() returns the throughput weight f * |cos(wi, n)| / pdf.
// Directions point away from the surface (wo towards the viewer, wi towards the light), pbrt's
// convention.
#pragma once
#include <memory>
#include <vector>

#include "render/rgb.h"

namespace wc {

struct BsdfSample {
  Vec3f wi;
  Rgb weight;  // f * |cos| / pdf (for a specular lobe: the lobe's Fresnel-chosen weight)
  float pdf = 0.f;
  bool specular = false;     // a delta lobe: no NEE, no MIS
  bool transmitted = false;  // crossed the surface (refraction)
  bool valid = false;        // false: the path ends (absorbed, or below the horizon)
};

class Bsdf {
 public:
  virtual ~Bsdf() = default;
  virtual Rgb f(const Vec3f& wo, const Vec3f& wi, const SurfacePoint& sp) const = 0;
  virtual float pdf(const Vec3f& wo, const Vec3f& wi, const SurfacePoint& sp) const = 0;
  virtual BsdfSample sample(const Vec3f& wo, const SurfacePoint& sp, float uc, Vec2f u) const = 0;
  virtual bool is_specular() const { return false; }  // only delta lobes (no NEE)
  virtual Rgb albedo(const SurfacePoint& sp) const = 0;  // for the albedo AOV and clay/toon
};

// Exact unpolarised Fresnel reflectance of a smooth dielectric interface; cos_i the cosine of
// the incident angle on the side the light arrives from, eta = n_transmitted / n_incident.
// Returns 1 under total internal reflection.
float fresnel_dielectric(float cos_i, float eta);

class Texture;  // render/texture.h: an RGB image read through OpenImageIO, bilinear, wrapping

std::unique_ptr<Bsdf> make_lambert(const Rgb& albedo, std::shared_ptr<const Texture> map = {});
// A rough conductor-like specular lobe (GGX/Trowbridge-Reitz, Smith G, Schlick Fresnel from
// `specular`) over a Lambertian base of `albedo` (optionally textured), energy split by the
// specular Fresnel.
std::unique_ptr<Bsdf> make_ggx(const Rgb& albedo, const Rgb& specular, float roughness,
                               std::shared_ptr<const Texture> map = {});
// A smooth dielectric interface (water): reflection or refraction chosen by exact Fresnel,
// total internal reflection. eta = ior inside / ior outside; the inside is the side opposite
// sp.ng (the mesh's winding faces out of the water). Absorption inside is the integrator's
// (absorb(), render/direct_light.h, over the path length).
std::unique_ptr<Bsdf> make_dielectric(float eta);

// A surface's material as a scene describes it: the set's `material` (author/scene_set.h) or an
// OBJ model's MTL (core/obj_model.h: Kd, Ks, roughness from Ns, map_Kd).
struct MaterialSpec {
  Rgb color{0.8f, 0.8f, 0.8f};  // diffuse albedo (times the texture where there is one)
  Rgb specular;                 // black: no specular lobe
  float roughness = 0.5f;
  std::shared_ptr<const Texture> texture;  // may be null
};

struct MaterialEntry {
  const char* name;
  const char* summary;                 // one line, for docs
  bool (*takes)(const MaterialSpec&);  // whether this material is the spec's
  std::unique_ptr<Bsdf> (*make)(const MaterialSpec&);
};
// THE table of surface materials (materials.cpp), in the order they are tried. Each material
// is one file, bsdf_NAME.cpp, defining make_NAME_material(const MaterialSpec&), plus its line.
const std::vector<MaterialEntry>& material_table();
// The material of the first entry that takes `m` (GGX where the specular colour is not black,
// else Lambertian).
std::unique_ptr<Bsdf> make_material(const MaterialSpec& m);

}  // namespace wc
