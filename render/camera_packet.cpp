// Camera rays in coherent packets (docs/rendering.md "Speed"): the samples of one pixel leave
// the camera within a pixel of each other, so the integrator traces them together with one
// rtcIntersect4/8/16 (Embree's packet traversal tests a BVH node against every ray of the
// packet at once) instead of one rtcIntersect1 each. Each lane's hit is finished exactly as
// World::intersect finishes a single ray's (World::finish_hit, HitDetail::Full).
#include <embree3/rtcore.h>

#include <type_traits>

#include "render/geometry.h"

namespace wc {

namespace {

template <int K, typename RayHitK>
void fill_packet(const Ray* rays, int n, int* valid, RayHitK& rh) {
  for (int j = 0; j < K; ++j) {
    const bool on = j < n;
    valid[j] = on ? -1 : 0;
    const Ray& r = rays[on ? j : 0];
    rh.ray.org_x[j] = r.o.x, rh.ray.org_y[j] = r.o.y, rh.ray.org_z[j] = r.o.z;
    rh.ray.dir_x[j] = r.d.x, rh.ray.dir_y[j] = r.d.y, rh.ray.dir_z[j] = r.d.z;
    rh.ray.tnear[j] = 0.f;  // as to_embree (geometry.h)
    rh.ray.tfar[j] = r.tmax;
    rh.ray.time[j] = r.time;
    rh.ray.mask[j] = ~0u;
    rh.ray.id[j] = 0;
    rh.ray.flags[j] = 0;
    rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
  }
}

template <typename RayHitK>
RTCRayHit lane(const RayHitK& rh, int j) {
  RTCRayHit one;
  one.ray.tfar = rh.ray.tfar[j];
  one.hit.Ng_x = rh.hit.Ng_x[j], one.hit.Ng_y = rh.hit.Ng_y[j], one.hit.Ng_z = rh.hit.Ng_z[j];
  one.hit.u = rh.hit.u[j], one.hit.v = rh.hit.v[j];
  one.hit.primID = rh.hit.primID[j];
  one.hit.geomID = rh.hit.geomID[j];
  one.hit.instID[0] = rh.hit.instID[0][j];
  return one;
}

}  // namespace

void World::intersect_packet(const Ray* rays, int n, SurfaceHit* hits) const {
  if (n <= 1) {
    if (n == 1) hits[0] = intersect(rays[0]);
    return;
  }
  if (log_)
    for (int j = 0; j < n; ++j) log_->push_back({rays[j], false});
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  auto run = [&](auto& rh, auto* valid, auto intersect_k, auto k) {
    constexpr int K = decltype(k)::value;
    fill_packet<K>(rays, n, valid, rh);
    intersect_k(valid, scene_.get(), &ctx, &rh);
    for (int j = 0; j < n; ++j) hits[j] = finish_hit(rays[j], lane(rh, j), HitDetail::Full);
  };
  if (n <= 4) {
    alignas(16) int valid[4];
    alignas(16) RTCRayHit4 rh;
    run(rh, valid, rtcIntersect4, std::integral_constant<int, 4>{});
  } else if (n <= 8) {
    alignas(32) int valid[8];
    alignas(32) RTCRayHit8 rh;
    run(rh, valid, rtcIntersect8, std::integral_constant<int, 8>{});
  } else {
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rh;
    run(rh, valid, rtcIntersect16, std::integral_constant<int, 16>{});
  }
}

}  // namespace wc
