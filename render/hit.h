// A ray and what it hits: the plain data the integrator, the styles and the film share.
// World units, z up; ray time in [0, 1] across the shutter (0: shutter open).
#pragma once
#include <limits>

#include "render/rgb.h"

namespace wc {

struct Ray {
  Vec3f o, d;  // origin, unit direction
  float time = 0.5f;
  float tmax = std::numeric_limits<float>::infinity();
};

enum class SurfaceKind { None, Water, Ground, Set, Object };

class Bsdf;

// A ray's nearest hit, interpolated (render/geometry.cpp).
struct SurfaceHit {
  bool valid = false;
  float distance = std::numeric_limits<float>::infinity();
  SurfaceKind kind = SurfaceKind::None;
  SurfacePoint sp;     // position, geometric and shading normals (the winding's side), (s, t)/uv
  Vec3f velocity;      // world units per second (water: interpolated per vertex; objects: pose)
  float foam = 0.f;    // water: the foam opacity at (s, t); 0 elsewhere
  float height = 0.f;  // water: height above the rest level (World::rest_z), world units
  int surface = -1;    // water: index of the surface; set/object: index in its list
  unsigned geom_id = ~0u, prim_id = ~0u, inst_id = ~0u;
  Vec2f bary;                      // Embree's (u, v) of the triangle: p = (1-u-v) p0 + u p1 + v p2
  const Bsdf* material = nullptr;  // the surface's own material (water: nullptr, see World)
};

// A triangle's vertex attribute at Embree's barycentrics (u, v): (1-u-v) a + u b + v c.
inline float bary(float a, float b, float c, float u, float v) {
  return a * (1 - u - v) + b * u + c * v;
}
inline Vec2f bary(const Vec2f& a, const Vec2f& b, const Vec2f& c, float u, float v) {
  return {bary(a.x, b.x, c.x, u, v), bary(a.y, b.y, c.y, u, v)};
}
inline Vec3f bary(const Vec3f& a, const Vec3f& b, const Vec3f& c, float u, float v) {
  return a * (1.f - u - v) + b * u + c * v;
}

}  // namespace wc
