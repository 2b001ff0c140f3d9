// wireframe: a clay-like shaded surface with the water mesh's triangle edges (the subdivided
// mesh the author verb writes) as lines kLineWidth pixels wide (primary hit, display
// referred). Shading: grey kWireAlbedo (kAmbient + (1 - kAmbient) N·L) from the key light
// (style_key_light.h), no shadows. Edges: the hit's barycentrics b0 = 1-u-v, b1 = u, b2 = v are
// divided by the lengths of their screen-space gradients, measured by finite differences with
// rays half a pixel over in x and in y that meet the same triangle, giving each edge's distance
// in pixels; a sample closer than half the width to an edge is ink. Each camera sample decides
// alone, so spp samples per pixel anti-alias the lines. Triangles under a pixel across are ink.
#include <algorithm>
#include <cmath>

#include "render/camera.h"
#include "render/film.h"
#include "render/geometry.h"
#include "render/style.h"
#include "render/style_key_light.h"

namespace wc {

namespace {
constexpr float kLineWidth = 1.f;  // pixels
constexpr float kWireAlbedo = 0.7f, kAmbient = 0.25f;
const Rgb kWireInk{0.9f, 0.35f, 0.05f};
const Rgb kWireSky{0.1f, 0.1f, 0.12f};

// The hit's barycentrics (b0, b1, b2) = (1-u-v, u, v) where the ray through film point
// (fx, fy) meets the same triangle; false when it meets another surface or nothing.
bool same_triangle_bary(const ShadeContext& ctx, const SurfaceHit& hit, float fx, float fy,
                        float time, Vec2f& uv) {
  const SurfaceHit h = ctx.world.intersect(ctx.camera.generate(fx, fy, {0.5f, 0.5f}, time));
  if (!h.valid || h.geom_id != hit.geom_id || h.prim_id != hit.prim_id || h.inst_id != hit.inst_id)
    return false;
  uv = h.bary;
  return true;
}

class Wireframe final : public Style {
 public:
  StyleKind kind() const override { return StyleKind::PrimaryHit; }
  bool display_referred() const override { return true; }

  Rgb shade(const ShadeContext& ctx, const Ray& ray, const SurfaceHit& hit,
            Sampler&) const override {
    if (!hit.valid) return kWireSky;
    Vec3f n = hit.sp.n;
    if (dot(n, ray.d) > 0) n = -n;
    const KeyLight key = key_light(ctx.lights, hit.sp.p);
    const float g = kWireAlbedo * (kAmbient + (1.f - kAmbient) * std::max(0.f, dot(n, key.wi)));
    const Rgb grey{g, g, g};
    if (hit.kind != SurfaceKind::Water) return grey;
    return edge_distance_px(ctx, ray, hit) < 0.5f * kLineWidth ? kWireInk : grey;
  }

 private:
  // The distance in pixels from the hit to its triangle's nearest edge. The map film point ->
  // barycentrics is affine over one triangle (perspective is projective, but over the step
  // kStep it is close enough): its gradient comes from rays kStep pixels over in x and in y
  // that meet the same triangle (forward, else backward differences). Where neither meets it
  // the triangle ends within kStep pixels of the sample: distance 0.
  static float edge_distance_px(const ShadeContext& ctx, const Ray& ray, const SurfaceHit& hit) {
    constexpr float kStep = 0.5f * kLineWidth;
    float fx, fy;
    if (!ctx.camera.project(hit.sp.p, fx, fy)) return 0.f;
    Vec2f c, dx, dy;
    if (!same_triangle_bary(ctx, hit, fx, fy, ray.time, c)) return 0.f;
    auto gradient = [&](float ox, float oy, Vec2f& g) {
      Vec2f b;
      if (same_triangle_bary(ctx, hit, fx + ox, fy + oy, ray.time, b)) {
        g = {(b.x - c.x) / kStep, (b.y - c.y) / kStep};
        return true;
      }
      if (same_triangle_bary(ctx, hit, fx - ox, fy - oy, ray.time, b)) {
        g = {(c.x - b.x) / kStep, (c.y - b.y) / kStep};
        return true;
      }
      return false;
    };
    if (!gradient(kStep, 0.f, dx) || !gradient(0.f, kStep, dy)) return 0.f;
    // b1 = u, b2 = v, b0 = 1 - u - v and their gradients (d/dx, d/dy) per pixel.
    const float b[3] = {1.f - c.x - c.y, c.x, c.y};
    const float gx[3] = {-dx.x - dx.y, dx.x, dx.y}, gy[3] = {-dy.x - dy.y, dy.x, dy.y};
    float d = INFINITY;
    for (int i = 0; i < 3; ++i) {
      const float len = std::hypot(gx[i], gy[i]);
      if (len > 0.f) d = std::min(d, std::max(0.f, b[i]) / len);
    }
    return d;
  }
};
}  // namespace

std::unique_ptr<Style> make_style_wireframe() {
  return std::make_unique<Wireframe>();
}

}  // namespace wc
