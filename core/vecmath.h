// The vector maths every module shares: 3-vectors (Vec3f, Vec3d) with dot, cross, length,
// normalize; 2-vectors (Vec2f, Vec2d); a 3×3 rotation (Mat3) and Blender's XYZ Euler angles; a
// unit quaternion [w, x, y, z] (Quat); a 3×4 affine transform (Affine). World units, z up.
#pragma once
#include <cmath>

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

struct Vec2d {
  double x = 0, y = 0;
};

// A 3×3 rotation.
struct Mat3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3d operator*(const Vec3d& v) const;
  Mat3 operator*(const Mat3& o) const;
};
// Euler angles in degrees, Blender's "XYZ Euler": R = Rz(z) Ry(y) Rx(x).
Mat3 euler_xyz_degrees(const Vec3d& deg);

// A unit quaternion [w, x, y, z].
struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
Quat quat_mul(const Quat& a, const Quat& b);
Vec3d quat_rotate(const Quat& q, const Vec3d& v);
Quat quat_axis_angle(const Vec3d& unit_axis, double radians);
// The shortest rotation taking unit vector a to unit vector b.
Quat quat_from_to(const Vec3d& a, const Vec3d& b);

// A 3x4 affine transform, rows (linear part | translation).
struct Affine {
  float m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
  Vec3f point(const Vec3f& p) const;
  Vec3f vector(const Vec3f& v) const;
  static Affine from_pose(const Vec3d& position, const Quat& q, double scale);
  static Affine from_euler(const Vec3d& position, const Vec3d& rotation_deg, double scale);
};

}  // namespace wc
