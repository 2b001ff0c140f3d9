// The authored water surface of one frame (docs/authoring.md): a triangle mesh whose vertices
// carry position, normal, surface coordinates (s,t), velocity and foam opacity. World units,
// z up; velocity in world units per second. Written by `author`, read by render and export.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace wc {

template <typename T>
struct Vec3 {
  T x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  constexpr Vec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  template <typename U>
  constexpr explicit Vec3(const Vec3<U>& o) : x(T(o.x)), y(T(o.y)), z(T(o.z)) {}
  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 operator*(T s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator/(T s) const { return {x / s, y / s, z / s}; }
  Vec3& operator+=(const Vec3& o) { return *this = *this + o; }
  Vec3& operator-=(const Vec3& o) { return *this = *this - o; }
  Vec3& operator*=(T s) { return *this = *this * s; }
};
using Vec3f = Vec3<float>;
using Vec3d = Vec3<double>;

template <typename T>
constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T>
constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <typename T>
T length(const Vec3<T>& a) {
  return std::sqrt(dot(a, a));
}
// a / |a|, or `fallback` when a is (nearly) zero.
template <typename T>
Vec3<T> normalize(const Vec3<T>& a, const Vec3<T>& fallback = {0, 0, 1}) {
  const T l = length(a);
  return l > T(1e-30) ? a / l : fallback;
}

struct Vec2f {
  float x = 0, y = 0;
};

struct Mesh {
  std::vector<Vec3f> position;                // world units
  std::vector<Vec3f> normal;                  // unit length
  std::vector<Vec2f> st;                      // surface coordinates in [0,1] (docs/authoring.md)
  std::vector<Vec3f> velocity;                // world units per second
  std::vector<float> foam;                    // opacity 0..1
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from the normal side

  std::size_t vertex_count() const { return position.size(); }
  void resize_vertices(std::size_t n);
};

// Throws Error (naming `what`) when the arrays differ in length, an index is out of range or a
// value is not finite.
void check_mesh(const Mesh& m, const char* what);

}  // namespace wc
