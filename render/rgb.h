// Small shading types shared by every part of render/: RGB radiance, a shading frame, a
// surface point. Linear Rec.709 RGB throughout; world units, z up.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/vecmath.h"

namespace wc {

// Linear RGB radiance, irradiance or reflectance: x red, y green, z blue. Its own type, not a
// Vec3f: a colour read from the scene (Vec3d) or an OBJ/MTL (Vec3f) becomes one through the
// explicit constructor, a vector shown as a colour (the normals style) likewise.
struct Rgb {
  float x = 0, y = 0, z = 0;
  constexpr Rgb() = default;
  constexpr Rgb(float r, float g, float b) : x(r), y(g), z(b) {}
  constexpr explicit Rgb(const Vec3f& v) : x(v.x), y(v.y), z(v.z) {}
  constexpr explicit Rgb(const Vec3d& v) : x(float(v.x)), y(float(v.y)), z(float(v.z)) {}
  // Component-wise.
  constexpr Rgb operator+(const Rgb& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Rgb operator-(const Rgb& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Rgb operator-() const { return {-x, -y, -z}; }
  constexpr Rgb operator*(const Rgb& o) const { return {x * o.x, y * o.y, z * o.z}; }
  constexpr Rgb operator/(const Rgb& o) const { return {x / o.x, y / o.y, z / o.z}; }
  constexpr Rgb operator*(float s) const { return {x * s, y * s, z * s}; }
  constexpr Rgb operator/(float s) const { return {x / s, y / s, z / s}; }
  Rgb& operator+=(const Rgb& o) { return *this = *this + o; }
  Rgb& operator-=(const Rgb& o) { return *this = *this - o; }
  Rgb& operator*=(const Rgb& o) { return *this = *this * o; }
  Rgb& operator*=(float s) { return *this = *this * s; }
  Rgb& operator/=(float s) { return *this = *this / s; }
};
constexpr Rgb operator*(float s, const Rgb& c) {
  return {s * c.x, s * c.y, s * c.z};
}
constexpr Rgb operator-(float s, const Rgb& c) {  // 1.f - t: {1 - t.x, 1 - t.y, 1 - t.z}
  return {s - c.x, s - c.y, s - c.z};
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
