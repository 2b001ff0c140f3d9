// Shadow rays through the water in one traversal (see shadow_filter.h; Embree 3's
// rtcSetGeometryOccludedFilterFunction, tutorials/intersection_filter).
#include "render/shadow_filter.h"

#include <algorithm>
#include <cmath>

#include "render/geometry.h"

namespace wc {

void init_shadow_context(ShadowContext& c, WaterCrossings* out) {
  rtcInitIntersectContext(&c.ctx);
  c.out = out;
}

void water_normals(const Mesh& m, unsigned prim, float u, float v, const Vec3f& ng_raw, Vec3f& n,
                   Vec3f& ng) {
  const auto& t = m.triangles[prim];
  const Vec3f& a = m.normal[std::size_t(t[0])];
  const Vec3f& b = m.normal[std::size_t(t[1])];
  const Vec3f& c = m.normal[std::size_t(t[2])];
  // Embree's geometric normal, (p1 - p0) x (p2 - p0) of the triangle at the ray's time:
  // counter-clockwise seen from above the water. (The positions are not read: on a mesh of
  // millions of triangles every vertex array read is a cache miss.)
  ng = normalize(ng_raw, Vec3f{0, 0, 1});
  n = normalize(a * (1.f - u - v) + b * u + c * v, ng);
  if (dot(n, ng) <= 0.f) n = ng;
}

void water_occlusion_filter(const RTCFilterFunctionNArguments* args) {
  const auto* sc = reinterpret_cast<const ShadowContext*>(args->context);
  WaterCrossings* out = sc->out;
  if (!out) return;  // a plain occlusion query: the water is opaque (the hit stands)
  const auto* frame = static_cast<const SurfaceFrame*>(args->geometryUserPtr);
  const unsigned N = args->N;
  for (unsigned i = 0; i < N; ++i) {
    if (args->valid[i] != -1) continue;
    args->valid[i] = 0;  // rejected: the traversal goes on through the water
    if (out->overflow) continue;
    const unsigned geom = RTCHitN_geomID(args->hit, N, i);
    const unsigned prim = RTCHitN_primID(args->hit, N, i);
    bool seen = false;  // Embree may report one triangle more than once
    for (int k = 0; k < out->count && !seen; ++k)
      seen = out->c[k].geom == geom && out->c[k].prim == prim;
    if (seen) continue;
    if (out->count == WaterCrossings::kMax) {
      out->overflow = true;
      args->valid[i] = -1;  // too many crossings: opaque, and the traversal may stop
      continue;
    }
    WaterCrossing& x = out->c[out->count++];
    x.geom = geom;
    x.prim = prim;
    x.frame = frame;
    __builtin_prefetch(&frame->mesh->triangles[prim]);  // read after the traversal
    x.t = RTCRayN_tfar(args->ray, N, i);                // the hit's distance, while the filter runs
    x.u = RTCHitN_u(args->hit, N, i);
    x.v = RTCHitN_v(args->hit, N, i);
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
  const auto* frame = static_cast<const SurfaceFrame*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i)
    if (args->valid[i] == -1)
      __builtin_prefetch(&frame->mesh->triangles[RTCHitN_primID(args->hit, args->N, i)]);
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
    water_normals(*x.frame->mesh, x.prim, x.u, x.v, {x.ng_raw[0], x.ng_raw[1], x.ng_raw[2]}, n, ng);
    x.n[0] = n.x, x.n[1] = n.y, x.n[2] = n.z;
    x.ng[0] = ng.x, x.ng[1] = ng.y, x.ng[2] = ng.z;
  }
}

bool World::water_crossings(const Ray& ray, WaterCrossings& out) const {
  if (log_) log_->push_back({ray, true, true});
  out.count = 0;
  out.overflow = false;
  ShadowContext sc;
  init_shadow_context(sc, &out);
  RTCRay r;
  to_embree(ray, r);
  rtcOccluded1(scene_.get(), &sc.ctx, &r);
  if (r.tfar < 0.f || out.overflow) return false;
  sort_crossings(out);
  crossing_normals(out);
  return true;
}

}  // namespace wc
