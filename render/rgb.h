// Small shading types shared by every part of render/: RGB radiance, a shading frame, a
// surface point. Linear Rec.709 RGB throughout; world units, z up.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/mesh.h"

namespace wc {

using Rgb = Vec3f;  // linear RGB radiance, irradiance or reflectance

inline Rgb mul(const Rgb& a, const Rgb& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
inline float max_component(const Rgb& a) { return std::max(a.x, std::max(a.y, a.z)); }
inline float luminance(const Rgb& a) { return 0.2126f * a.x + 0.7152f * a.y + 0.0722f * a.z; }
inline bool is_black(const Rgb& a) { return a.x == 0.f && a.y == 0.f && a.z == 0.f; }

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 1.f / kPi;

// An orthonormal frame around a unit normal n (Duff et al. 2017, branchless).
struct ShadingFrame {
  Vec3f s, t, n;
  ShadingFrame() = default;
  explicit ShadingFrame(const Vec3f& n_) : n(n_) {
    const float sign = std::copysign(1.f, n.z);
    const float a = -1.f / (sign + n.z);
    const float b = n.x * n.y * a;
    s = {1.f + sign * n.x * n.x * a, sign * b, -sign * n.x};
    t = {b, sign + n.y * n.y * a, -n.y};
  }
  Vec3f to_local(const Vec3f& v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
  Vec3f to_world(const Vec3f& v) const { return s * v.x + t * v.y + n * v.z; }
};

// What a material needs to know of the point it shades.
struct SurfacePoint {
  Vec3f p;   // world position
  Vec3f ng;  // geometric normal (unit, the side the mesh's winding faces)
  Vec3f n;   // shading normal (unit, same side as ng)
  Vec2f uv;  // texture coordinates (water: the surface's (s, t))
};

}  // namespace wc
