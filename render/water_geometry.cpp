// One water surface in Embree (see water_geometry.h).
#include "render/water_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "render/shadow_filter.h"
#include "render/vertex_buffers.h"

namespace wc {

namespace {

std::unique_ptr<WaterGrid> grid_of(const Mesh& m, bool try_grid) {
  auto grid = std::make_unique<WaterGrid>();
  if (!try_grid || !find_water_grid(m, *grid)) grid.reset();
  return grid;
}

}  // namespace

WaterGeometry::WaterGeometry(const EmbreeDevice& device, const Mesh& m, bool try_grid, int steps,
                             bool refit)
    : device_(device),
      grid_(grid_of(m, try_grid)),
      geom_(device, grid_ ? RTC_GEOMETRY_TYPE_GRID : RTC_GEOMETRY_TYPE_TRIANGLE),
      nv_(m.vertex_count()),
      steps_(steps),
      triangles_(m.triangles.size()) {
  surface_.grid = grid_.get();
  vertices_ = padded_vertices(nv_, steps_);
  shade_.resize(nv_);
  surface_.shade = shade_.data();
  RTCGeometry g = geom_.get();
  share_vertex_steps(g, vertices_, nv_, steps_);
  // Shadow rays pass the water in one traversal (render/shadow_filter.h).
  rtcSetGeometryOccludedFilterFunction(g, &water_occlusion_filter);
  // Triangles: prefetch a candidate hit's vertex indices (render/shadow_filter.h). Not on a
  // grid, whose hit needs no index read: there the filter call cost more than it saved
  // (render_bench part 1, three interleaved pairs: 55-59% -> 56-61% of bare at shutter 0).
  if (!grid_) rtcSetGeometryIntersectFilterFunction(g, &water_prefetch_filter);
  if (grid_)
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_GRID, 0, RTC_FORMAT_GRID, grid_->tiles.data(), 0,
                               sizeof(RTCGrid), grid_->tiles.size());
  rtcSetGeometryUserData(g, &surface_);
  rtcSetGeometryBuildQuality(g, refit ? RTC_BUILD_QUALITY_REFIT : RTC_BUILD_QUALITY_MEDIUM);
  device_.check("water geometry");
}

void WaterGeometry::update(const SurfaceFrame& frame, float dt) {
  const Mesh& m = *frame.mesh;
  if (m.vertex_count() != nv_ || m.triangles.size() != triangles_)
    throw Error("internal: the water's topology changed between frames");
  // The mesh's triangles are Embree's index buffer (three ints a triangle, as UINT3); set
  // again only where the mesh's array moved (a mesh read anew from a file).
  static_assert(sizeof(m.triangles[0]) == 3 * sizeof(unsigned));
  if (!grid_ && m.triangles.data() != indices_) {
    indices_ = m.triangles.data();
    rtcSetSharedGeometryBuffer(geom_.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices_, 0,
                               3 * sizeof(unsigned), triangles_);
    device_.check("water indices");
  }
  frame_ = frame;
  surface_.mesh = frame_.mesh;
  // Both time steps in one parallel pass over the vertices.
  const float k0 = steps_ == 1 ? 0.f : -0.5f * dt, k1 = 0.5f * dt;
  float* out0 = vertices_.data();
  float* out1 = vertices_.data() + (3 * nv_ + 1);
  const bool two = steps_ == 2;
  const WaterGrid* grid = grid_.get();
  // Embree's vertex j: the mesh's vertex j, or on a grid the mesh vertex at grid point j.
  parallel_for(
      0, int(nv_),
      [&](int j0, int j1) {
        for (int j = j0; j < j1; ++j) {
          const std::size_t i =
              grid ? grid->mesh_vertex(j % grid->width, j / grid->width) : std::size_t(j);
          const Vec3f& x = m.position[i];
          const Vec3f& v = m.velocity[i];
          shade_[std::size_t(j)] = {m.normal[i], m.st[i], m.foam[i]};
          const Vec3f p = x + v * k0;
          float* o = out0 + 3 * std::size_t(j);
          o[0] = p.x, o[1] = p.y, o[2] = p.z;
          if (two) {
            const Vec3f q = x + v * k1;
            float* o1 = out1 + 3 * std::size_t(j);
            o1[0] = q.x, o1[1] = q.y, o1[2] = q.z;
          }
        }
      },
      16384);
  // The frame's bounds for the manifold solver's seeds (render/manifold_light.cpp): one pass.
  float slope = 0.f, top = -INFINITY, bottom = INFINITY;
  for (std::size_t j = 0; j < nv_; ++j) {
    const Vec3f& n = shade_[j].n;
    const float h = std::sqrt(n.x * n.x + n.y * n.y);
    slope = std::max(slope, n.z > 1e-3f ? h / n.z : 1e3f);
    top = std::max(top, out0[3 * j + 2]);
    bottom = std::min(bottom, out0[3 * j + 2]);
    if (two) top = std::max(top, out1[3 * j + 2]), bottom = std::min(bottom, out1[3 * j + 2]);
  }
  max_slope_ = slope, max_z_ = top, min_z_ = bottom;
  for (int s = 0; s < steps_; ++s)
    rtcUpdateGeometryBuffer(geom_.get(), RTC_BUFFER_TYPE_VERTEX, unsigned(s));
  rtcCommitGeometry(geom_.get());
}

void WaterGeometry::fill_hit(unsigned prim, float u_embree, float v_embree, const Vec3f& ng_raw,
                             float rest_z, HitDetail detail, SurfaceHit& h) const {
  const Mesh& m = *frame_.mesh;
  const WaterTriangle t = water_triangle(surface_, prim, u_embree, v_embree);
  h.prim_id = t.id;
  h.bary = {t.u, t.v};
  const ShadeVertex* shade = surface_.shade;
  water_normals(shade, t, water_ng(surface_, ng_raw), h.sp.n, h.sp.ng);
  if (detail == HitDetail::Shape) return;
  const unsigned a = t.a, b = t.b, c = t.c;
  const float u = t.u, v = t.v;
  h.height = h.sp.p.z - rest_z;
  if (detail == HitDetail::Full) {  // camera hits only: read from the mesh
    const WaterSurface& s = surface_;
    h.velocity = bary(m.velocity[mesh_vertex(s, a)], m.velocity[mesh_vertex(s, b)],
                      m.velocity[mesh_vertex(s, c)], u, v);
  }
  h.sp.uv = bary(shade[a].st, shade[b].st, shade[c].st, u, v);
  if (const Field* f = frame_.foam_map) {
    const int fw = f->width(), fh = f->height();
    const float y = std::clamp(1.f - h.sp.uv.y, 0.f, 1.f) * float(fh - 1);
    if (!frame_.closed_around) {
      h.foam = f->sample(std::clamp(h.sp.uv.x, 0.f, 1.f) * float(fw - 1), y);
    } else {
      float x = h.sp.uv.x * float(fw);
      x -= std::floor(x / float(fw)) * float(fw);
      const int x0 = std::min(int(x), fw - 1), x1 = (x0 + 1) % fw;
      const float al = x - float(x0);
      h.foam = (1 - al) * f->sample(float(x0), y) + al * f->sample(float(x1), y);
    }
  } else {
    h.foam = bary(shade[a].foam, shade[b].foam, shade[c].foam, u, v);
  }
  h.foam = std::clamp(h.foam, 0.f, 1.f);
}

}  // namespace wc
