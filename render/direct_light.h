// Next-event estimation, one strategy per `render.caustics` mode (docs/rendering.md
// "Caustics"): how a non-specular path vertex gathers light from the LightSet, and whether a
// BSDF-sampled path that reaches a light after crossing the water is counted. "off": shadow
// rays pass the water surface with Fresnel transmittance and Beer–Lambert absorption (the bed
// is sunlit, no caustic pattern) and light reached through a refraction after a diffuse bounce
// is not counted again; "path": the water is opaque to shadow rays, caustics come from plain
// path tracing; "manifold" (render/manifold_light.h): the sun and point lights connected
// through one refraction at the surface by specular manifold solving, the rest as in "off".
#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "author/render_settings.h"
#include "render/hit.h"

namespace wc {

class Bsdf;
class LightSet;
class World;

struct WaterOptics {
  Rgb sigma_a;      // environment.water_absorption, per world unit
  Rgb deep_colour;  // environment.water_color
  Rgb ambient;      // the lights' unoccluded downwelling irradiance / pi (in-scattering)
  float ior = 1.333f;
  // Per water surface (body): its rest level, the lowest point of its placed base at rest,
  // where the body continues flat beyond its footprint (render/water_edge.h).
  std::vector<float> rest_level;
  // body's rest level; not finite (no continuation) for an unknown body.
  float rest_level_of(int body) const {
    return body >= 0 && std::size_t(body) < rest_level.size()
               ? rest_level[std::size_t(body)]
               : std::numeric_limits<float>::infinity();
  }
};

// exp(-sigma d) per channel, 1 where sigma is 0 (also for an infinite d).
Rgb absorb(const Rgb& sigma, float d);
// A ray origin off the surface on the side of w (against self-intersection).
Vec3f offset_origin(const SurfacePoint& sp, const Vec3f& w);

struct ShadingVertex {
  const SurfaceHit& hit;
  const Bsdf& bsdf;
  Vec3f wo;
  float time;
  bool in_water;  // the vertex lies inside the water (below its surface)
  int body = -1;  // in the water: the surface whose water it is in (WaterOptics::rest_level)
};

class DirectLight {
 public:
  virtual ~DirectLight() = default;
  // The light arriving at v and scattered towards wo, MIS-weighted against BSDF sampling
  // (throughput not included). u: three uniform numbers.
  virtual Rgb estimate(const ShadingVertex& v, float u_select, Vec2f u,
                       std::uint64_t& rays) const = 0;
  // Whether light a BSDF-sampled path reaches after crossing the water (since its last
  // non-specular vertex) is counted.
  virtual bool counts_light_through_water() const = 0;
  // The lights (bit i: light i of the LightSet) that next-event estimation at `x`, a diffuse
  // vertex in the air (not on the water), connects through one reflection off `water`'s air
  // side, every solution on that surface ("manifold"); a BSDF-sampled path from x whose one
  // specular bounce is that reflection then leaves them out when it escapes. The choice
  // depends on x and the ray time alone, not on a light sample, so the two techniques split
  // each light's reflected paths between them without bias.
  virtual std::uint64_t reflection_connected_lights(const SurfaceHit& water, const SurfacePoint& x,
                                                    float time) const {
    (void)water, (void)x, (void)time;
    return 0;
  }
};

std::unique_ptr<DirectLight> make_direct_light(Caustics mode, const World& world,
                                               const LightSet& lights, const WaterOptics& water);

// The unoccluded downwelling irradiance / pi at p from every light (Monte Carlo, fixed seed).
Rgb downwelling_radiance(const LightSet& lights, const Vec3f& p);

}  // namespace wc
