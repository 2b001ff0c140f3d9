// The water's edge (see water_edge.h).
#include "render/water_edge.h"

#include <cmath>

namespace wc {

EdgeCrossing water_edge_exit(const Vec3f& o, const Vec3f& d, float rest, float end,
                             SegmentEnd what) {
  if (!std::isfinite(rest) || !(d.z > 0.f) || what == SegmentEnd::LeavesWater) return {};
  if (o.z < rest) {
    const float t = (rest - o.z) / d.z;
    if (t < end) return {EdgeExit::Continuation, t};
    return {};
  }
  // Above the rest level and rising: inside the footprint the segment would meet the surface
  // from inside (a crest) or an object in the water; meeting neither, it left sideways.
  if (what == SegmentEnd::Opaque) return {};
  return {EdgeExit::Air, 0.f};
}

SurfaceHit continuation_hit(const Ray& r, float t, float rest, int body, float rest_z) {
  SurfaceHit h;
  h.valid = true;
  h.distance = t;
  h.kind = SurfaceKind::Water;
  h.sp.p = r.o + r.d * t;
  h.sp.p.z = rest;
  h.sp.ng = h.sp.n = {0, 0, 1};
  h.sp.uv = {0, 0};
  h.height = rest - rest_z;
  h.surface = body;
  return h;
}

}  // namespace wc
