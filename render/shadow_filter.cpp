// Shadow rays through the water in one traversal (see shadow_filter.h; Embree 3's
// rtcSetGeometryOccludedFilterFunction, tutorials/intersection_filter).
#include "render/shadow_filter.h"

#include <algorithm>
#include <cmath>

namespace wc {

namespace {

// What reading a hit's triangle touches first: the triangle's vertex indices; on a grid
// nothing (the indices are arithmetic), so its vertices' shading attributes.
void prefetch_hit(const WaterSurface& s, unsigned prim, float u, float v) {
  if (!s.grid) {
    __builtin_prefetch(&s.mesh->triangles[prim]);
    return;
  }
  const WaterTriangle t = grid_triangle(*s.grid, prim, u, v);
  __builtin_prefetch(&s.shade[t.a]);
  __builtin_prefetch(&s.shade[t.b]);
  __builtin_prefetch(&s.shade[t.c]);
}

}  // namespace

void init_shadow_context(ShadowContext& c, WaterCrossings* out) {
  rtcInitIntersectContext(&c.ctx);
  c.out = out;
}

void water_occlusion_filter(const RTCFilterFunctionNArguments* args) {
  const auto* sc = reinterpret_cast<const ShadowContext*>(args->context);
  WaterCrossings* out = sc->out;
  if (!out) return;  // a plain occlusion query: the water is opaque (the hit stands)
  const auto* surface = static_cast<const WaterSurface*>(args->geometryUserPtr);
  const unsigned N = args->N;
  for (unsigned i = 0; i < N; ++i) {
    if (args->valid[i] != -1) continue;
    args->valid[i] = 0;  // rejected: the traversal goes on through the water
    if (out->overflow) continue;
    const unsigned geom = RTCHitN_geomID(args->hit, N, i);
    const unsigned prim = RTCHitN_primID(args->hit, N, i);
    const float u = RTCHitN_u(args->hit, N, i), v = RTCHitN_v(args->hit, N, i);
    bool seen = false;  // Embree may report one hit more than once (a grid tile holds many)
    for (int k = 0; k < out->count && !seen; ++k)
      seen =
          out->c[k].geom == geom && out->c[k].prim == prim && out->c[k].u == u && out->c[k].v == v;
    if (seen) continue;
    if (out->count == WaterCrossings::kMax) {
      out->overflow = true;
      args->valid[i] = -1;  // too many crossings: opaque, and the traversal may stop
      continue;
    }
    WaterCrossing& x = out->c[out->count++];
    x.geom = geom;
    x.prim = prim;
    x.surface = surface;
    prefetch_hit(*surface, prim, u, v);   // read after the traversal
    x.t = RTCRayN_tfar(args->ray, N, i);  // the hit's distance, while the filter runs
    x.u = u;
    x.v = v;
    x.ng_raw[0] = RTCHitN_Ng_x(args->hit, N, i);
    x.ng_raw[1] = RTCHitN_Ng_y(args->hit, N, i);
    x.ng_raw[2] = RTCHitN_Ng_z(args->hit, N, i);
    const Vec3f o{RTCRayN_org_x(args->ray, N, i), RTCRayN_org_y(args->ray, N, i),
                  RTCRayN_org_z(args->ray, N, i)};
    const Vec3f d{RTCRayN_dir_x(args->ray, N, i), RTCRayN_dir_y(args->ray, N, i),
                  RTCRayN_dir_z(args->ray, N, i)};
    const Vec3f p = o + d * x.t;
    // offset_origin's (direct_light.cpp): 2e-5 of the point's largest coordinate, at least 1.
    x.eps = 2e-5f * std::max({1.f, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  }
}

void water_prefetch_filter(const RTCFilterFunctionNArguments* args) {
  const auto* surface = static_cast<const WaterSurface*>(args->geometryUserPtr);
  const unsigned N = args->N;
  for (unsigned i = 0; i < N; ++i)
    if (args->valid[i] == -1)
      prefetch_hit(*surface, RTCHitN_primID(args->hit, N, i), RTCHitN_u(args->hit, N, i),
                   RTCHitN_v(args->hit, N, i));
}

void sort_crossings(WaterCrossings& xs) {
  WaterCrossing* c = xs.c;
  std::sort(c, c + xs.count,
            [](const WaterCrossing& a, const WaterCrossing& b) { return a.t < b.t; });
  // A hit within the offset of the crossing kept before it is that crossing seen again (a ray
  // through an edge meets both triangles; the per-crossing loop restarted the ray that far off
  // the surface and never saw the second).
  int kept = 0;
  for (int k = 0; k < xs.count; ++k) {
    if (kept > 0 && c[k].t - c[kept - 1].t <= c[kept - 1].eps) continue;
    c[kept++] = c[k];
  }
  xs.count = kept;
}

void crossing_normals(WaterCrossings& xs) {
  for (int k = 0; k < xs.count; ++k) {
    WaterCrossing& x = xs.c[k];
    Vec3f n, ng;
    const WaterSurface& s = *x.surface;
    water_normals(s.shade, water_triangle(s, x.prim, x.u, x.v),
                  water_ng(s, {x.ng_raw[0], x.ng_raw[1], x.ng_raw[2]}), n, ng);
    x.n[0] = n.x, x.n[1] = n.y, x.n[2] = n.z;
    x.ng[0] = ng.x, x.ng[1] = ng.y, x.ng[2] = ng.z;
  }
}

bool trace_water_crossings(RTCScene scene, RTCRay& ray, WaterCrossings& out) {
  out.count = 0;
  out.overflow = false;
  ShadowContext sc;
  init_shadow_context(sc, &out);
  rtcOccluded1(scene, &sc.ctx, &ray);
  if (ray.tfar < 0.f || out.overflow) return false;
  sort_crossings(out);
  crossing_normals(out);
  return true;
}

}  // namespace wc
