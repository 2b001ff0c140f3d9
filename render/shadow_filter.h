// Shadow rays through the water in one Embree traversal (docs/rendering.md "Caustics", "Speed"):
// in caustics "off" a shadow ray passes the water surface with Fresnel transmittance and
// absorption. Instead of one rtcIntersect1 per crossing, World::water_crossings traces ONE
// rtcOccluded1 whose occlusion filter on the water geometries (water_occlusion_filter, set by
// World on each water geometry) records every water hit and rejects it, so the traversal goes on
// to tmax; an opaque hit (ground, set, object: no filter) ends it as occluded. The crossings are
// then sorted by distance (Embree reports them in traversal order) and hits of one crossing
// (a ray through an edge meets both triangles) merged, as the per-crossing loop's offset origin
// did. Any other occlusion query (caustics "path", the styles) sets no record: the filter
// accepts the hit and the water is opaque.
#pragma once
#include <embree3/rtcore.h>

#include "core/vecmath.h"
#include "render/water_grid.h"

namespace wc {

// One crossing of the water's surface by a shadow ray. Plain floats: a WaterCrossings on the
// stack of every shadow ray is left uninitialised past `count`. The filter records the hit
// (and prefetches the triangle's vertex indices); World::water_crossings fills the normals
// once the traversal is done, for the crossings that count (none when the ray is blocked).
struct WaterCrossing {
  float t;                      // distance from the ray's origin
  float u, v;                   // Embree's barycentrics
  float ng_raw[3];              // Embree's geometric normal (unnormalised)
  float eps;                    // the offset a ray origin leaves off this point (offset_origin)
  unsigned geom;                // Embree geometry id (a water surface)
  unsigned prim;                // Embree's primitive (a triangle, or a grid tile)
  const WaterSurface* surface;  // the surface's mesh (and grid)
  float n[3];                   // shading normal at the hit (as World::intersect_shape)
  float ng[3];                  // geometric normal, unit
  Vec3f shading_normal() const { return {n[0], n[1], n[2]}; }
  Vec3f geometric_normal() const { return {ng[0], ng[1], ng[2]}; }
};

struct WaterCrossings {
  static constexpr int kMax = 64;  // hits recorded; more: `overflow` (treated as opaque)
  int count = 0;
  bool overflow = false;
  WaterCrossing c[kMax];
};

// The context every rtcOccluded1 of World passes: Embree hands &ctx to the filter, which reads
// `out` (nullptr: accept water hits, the water is opaque).
struct ShadowContext {
  RTCIntersectContext ctx;  // first member: the filter casts the context back
  WaterCrossings* out = nullptr;
};
void init_shadow_context(ShadowContext& c, WaterCrossings* out);

// The occlusion filter of a water geometry; its user data is the water's WaterSurface (the
// mesh's triangles and normals, the grid's layout).
void water_occlusion_filter(const RTCFilterFunctionNArguments* args);

// The intersection filter of a triangle water geometry (not set on a grid, whose hit reads no
// indices): prefetches a candidate hit's vertex indices, which World::intersect reads as soon
// as the traversal returns; accepts every hit.
void water_prefetch_filter(const RTCFilterFunctionNArguments* args);

// The shadow ray `ray` (Embree's, from to_embree) through `scene` with the water's crossings
// recorded in `out` (World::water_crossings): false when an opaque hit blocks it or the
// crossings overflow, else true with them sorted and merged (sort_crossings) and their normals
// filled (crossing_normals).
bool trace_water_crossings(RTCScene scene, RTCRay& ray, WaterCrossings& out);

// Sorts the recorded crossings by distance and merges hits closer than a crossing's offset
// (the same crossing reported by two triangles).
void sort_crossings(WaterCrossings& xs);
// Fills each crossing's normals (water_normals).
void crossing_normals(WaterCrossings& xs);

}  // namespace wc
