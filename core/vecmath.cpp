// Mat3, Quat and Affine (core/vecmath.h).
#include "core/vecmath.h"

#include <algorithm>
#include <cmath>

namespace wc {

Vec3d Mat3::operator*(const Vec3d& v) const {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

Mat3 Mat3::operator*(const Mat3& o) const {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = 0;
      for (int k = 0; k < 3; ++k) r.m[i][j] += m[i][k] * o.m[k][j];
    }
  return r;
}

Mat3 euler_xyz_degrees(const Vec3d& deg) {
  const double k = M_PI / 180.0;
  const double cx = std::cos(deg.x * k), sx = std::sin(deg.x * k);
  const double cy = std::cos(deg.y * k), sy = std::sin(deg.y * k);
  const double cz = std::cos(deg.z * k), sz = std::sin(deg.z * k);
  Mat3 rx, ry, rz;
  rx.m[1][1] = cx, rx.m[1][2] = -sx, rx.m[2][1] = sx, rx.m[2][2] = cx;
  ry.m[0][0] = cy, ry.m[0][2] = sy, ry.m[2][0] = -sy, ry.m[2][2] = cy;
  rz.m[0][0] = cz, rz.m[0][1] = -sz, rz.m[1][0] = sz, rz.m[1][1] = cz;
  return rz * (ry * rx);
}

Quat quat_mul(const Quat& a, const Quat& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Vec3d quat_rotate(const Quat& q, const Vec3d& v) {
  const Vec3d u{q.x, q.y, q.z};
  const Vec3d t = cross(u, v) * 2.0;
  return v + t * q.w + cross(u, t);
}

Quat quat_axis_angle(const Vec3d& a, double rad) {
  const double s = std::sin(rad / 2);
  return {std::cos(rad / 2), a.x * s, a.y * s, a.z * s};
}

Quat quat_from_to(const Vec3d& a, const Vec3d& b) {
  const double d = std::clamp(dot(a, b), -1.0, 1.0);
  Vec3d axis = cross(a, b);
  if (length(axis) < 1e-12) {
    if (d > 0) return {};
    axis = std::fabs(a.x) < 0.9 ? cross(a, Vec3d{1, 0, 0}) : cross(a, Vec3d{0, 1, 0});
  }
  return quat_axis_angle(normalize(axis), std::acos(d));
}

Vec3f Affine::point(const Vec3f& p) const {
  return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
          m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
          m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
}
Vec3f Affine::vector(const Vec3f& v) const {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}
Affine Affine::from_pose(const Vec3d& position, const Quat& q, double scale) {
  Affine a;
  const Vec3d c[3] = {quat_rotate(q, {1, 0, 0}), quat_rotate(q, {0, 1, 0}),
                      quat_rotate(q, {0, 0, 1})};  // the columns
  for (int k = 0; k < 3; ++k) {
    a.m[0][k] = float(c[k].x * scale);
    a.m[1][k] = float(c[k].y * scale);
    a.m[2][k] = float(c[k].z * scale);
  }
  a.m[0][3] = float(position.x), a.m[1][3] = float(position.y), a.m[2][3] = float(position.z);
  return a;
}
Affine Affine::from_euler(const Vec3d& position, const Vec3d& rotation_deg, double scale) {
  const Mat3 R = euler_xyz_degrees(rotation_deg);
  Affine a;
  const double t[3] = {position.x, position.y, position.z};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) a.m[r][k] = float(R.m[r][k] * scale);
    a.m[r][3] = float(t[r]);
  }
  return a;
}

}  // namespace wc
