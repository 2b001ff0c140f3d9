// The "off" and "path" strategies of next-event estimation (render/direct_light.h), declared
// here so that the "manifold" one (render/manifold_light.h) can sample the lights it does not
// connect through the surface (the sky, an HDRI) and the vertices in the air as "off" does.
#pragma once
#include "render/direct_light.h"

namespace wc {

class NextEvent : public DirectLight {
 public:
  NextEvent(Caustics mode, const World& w, const LightSet& l, const WaterOptics& o);
  bool counts_light_through_water() const override;
  Rgb estimate(const ShadingVertex& v, float u_select, Vec2f u, std::uint64_t& rays) const override;
  // The sample of light i (of the LightSet) at v, MIS-weighted where no water is crossed.
  Rgb estimate_one(std::size_t i, const ShadingVertex& v, Vec2f u, std::uint64_t& rays) const;

 private:
  Rgb transmittance(const ShadingVertex& v, const Vec3f& wi, float dist, bool& crossed,
                    std::uint64_t& rays) const;
  Rgb through_surface(Rgb t, float c, float len, bool inside) const;
  Rgb inside_light(const Rgb& t, float d) const;

  Caustics mode_;
  const World& world_;
  const LightSet& lights_;
  WaterOptics water_;
};

}  // namespace wc
