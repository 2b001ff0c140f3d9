// A water surface's footprint for the set pieces (see set_piece_kinds.h), and the noise and
// small helpers the pieces share.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "author/scene.h"
#include "author/set_piece_kinds.h"
#include "core/error.h"
#include "core/json_io.h"

namespace wc {

namespace {

constexpr double kPi = std::numbers::pi;

// The distance in xy from p to the segment ab, and the fraction along it of the nearest point.
double segment_distance(double px, double py, const Vec3d& a, const Vec3d& b, double& f) {
  const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
  f = l2 > 0 ? std::clamp(((px - a.x) * ex + (py - a.y) * ey) / l2, 0.0, 1.0) : 0.0;
  const double dx = px - (a.x + f * ex), dy = py - (a.y + f * ey);
  return std::sqrt(dx * dx + dy * dy);
}

double hash01(std::int64_t x, std::int64_t y, unsigned seed) {
  std::uint64_t h = std::uint64_t(x) * 0x9E3779B97F4A7C15ull ^
                    std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
                    (std::uint64_t(seed) + 1) * 0x165667B19E3779F9ull;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  return double(h >> 11) * (1.0 / 9007199254740992.0);
}

double value_noise(double x, double y, unsigned seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy);
  double u = x - fx, v = y - fy;
  u = u * u * (3 - 2 * u), v = v * v * (3 - 2 * v);
  const double a = hash01(ix, iy, seed), b = hash01(ix + 1, iy, seed);
  const double c = hash01(ix, iy + 1, seed), d = hash01(ix + 1, iy + 1, seed);
  return (a * (1 - u) + b * u) * (1 - v) + (c * (1 - u) + d * u) * v;
}

}  // namespace

double fbm(double x, double y, int octaves, unsigned seed) {
  double s = 0, amp = 0.5, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    s += amp * value_noise(x, y, seed + unsigned(o) * 7919u);
    norm += amp;
    x = x * 2.03 + 17.1, y = y * 2.03 - 5.3;
    amp *= 0.5;
  }
  return s / norm;
}

double Footprint::signed_distance(double x, double y, double* rest_here) const {
  if (rest_here) *rest_here = rest;
  if (kind == BaseKind::Strip) {
    double best = std::numeric_limits<double>::infinity(), z = rest;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      double f;
      const double d = segment_distance(x, y, line[i], line[i + 1], f);
      if (d < best) best = d, z = line[i].z + f * (line[i + 1].z - line[i].z);
    }
    if (rest_here) *rest_here = z;
    return best - half_width;
  }
  // Into the footprint's own frame (the yaw undone).
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double lx = c * (x - cx) + s * (y - cy), ly = -s * (x - cx) + c * (y - cy);
  if (kind == BaseKind::Rectangle) {
    const double qx = std::fabs(lx) - hx, qy = std::fabs(ly) - hy;
    const double ox = std::max(qx, 0.0), oy = std::max(qy, 0.0);
    return std::sqrt(ox * ox + oy * oy) + std::min(std::max(qx, qy), 0.0);
  }
  const double r = std::sqrt(lx * lx + ly * ly);
  return kind == BaseKind::Ring && r_in > 0 ? std::max(r - r_out, r_in - r) : r - r_out;
}

std::array<double, 4> Footprint::bounds() const {
  if (kind == BaseKind::Strip) {
    std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
    for (const Vec3d& p : line) {
      b[0] = std::min(b[0], p.x - half_width), b[1] = std::min(b[1], p.y - half_width);
      b[2] = std::max(b[2], p.x + half_width), b[3] = std::max(b[3], p.y + half_width);
    }
    return b;
  }
  const double e = kind == BaseKind::Rectangle ? std::hypot(hx, hy) : r_out;
  return {cx - e, cy - e, cx + e, cy + e};
}

std::vector<std::array<double, 2>> Footprint::outline(double offset, int segments) const {
  std::vector<std::array<double, 2>> out;
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto place = [&](double lx, double ly) {
    out.push_back({cx + c * lx - s * ly, cy + s * lx + c * ly});
  };
  if (kind == BaseKind::Rectangle) {
    const double ax = hx + offset, ay = hy + offset;
    place(-ax, -ay), place(ax, -ay), place(ax, ay), place(-ax, ay);
    return out;
  }
  const double r = r_out + offset;
  for (int i = 0; i < segments; ++i) {
    const double t = 2 * kPi * i / segments;
    place(r * std::cos(t), r * std::sin(t));
  }
  return out;
}

Footprint surface_footprint(const SurfaceSettings& s, const std::string& what) {
  const BaseGrid g = make_base_grid(s.base, s.source->width(), s.source->height(), what);
  const Placement& pl = s.shape.placement;
  const Mat3 R = pl.rotation();
  auto world = [&](int x, int y) {
    return pl.position + R * (g.point.at(x, y, g.width) * pl.scale);
  };
  Footprint fp;
  fp.kind = s.base.kind;
  fp.rest = std::numeric_limits<double>::infinity();
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) fp.rest = std::min(fp.rest, world(x, y).z);
  if (fp.kind == BaseKind::Strip) {
    // The centre line from the strip's two edges (rows 0 and H-1), column by column.
    double hw = 0;
    for (int x = 0; x < g.width; ++x) {
      const Vec3d a = world(x, 0), b = world(x, g.height - 1);
      fp.line.push_back((a + b) * 0.5);
      hw += 0.5 * std::hypot(b.x - a.x, b.y - a.y);
    }
    fp.half_width = hw / g.width;
    return fp;
  }
  if (std::fabs(pl.rotation_deg.x) > 1e-9 || std::fabs(pl.rotation_deg.y) > 1e-9)
    throw Error(what + ": a set piece needs the surface turned about z only (rotation [0, 0, z])");
  fp.cx = pl.position.x, fp.cy = pl.position.y;
  fp.yaw = pl.rotation_deg.z * kPi / 180;
  fp.hx = 0.5 * s.base.size_x * pl.scale, fp.hy = 0.5 * s.base.size_y * pl.scale;
  fp.r_in = s.base.inner_radius * pl.scale, fp.r_out = s.base.outer_radius * pl.scale;
  return fp;
}

void set_vertex_normals(SetPieceMesh& m) {
  m.normal.assign(m.position.size(), Vec3f{0, 0, 0});
  for (const auto& t : m.triangles) {
    const Vec3f &a = m.position[std::size_t(t[0])], &b = m.position[std::size_t(t[1])],
                &c = m.position[std::size_t(t[2])];
    const Vec3f n = cross(b - a, c - a);  // twice the area, along the normal
    for (int k : t) m.normal[std::size_t(k)] += n;
  }
  for (Vec3f& n : m.normal) n = normalize(n);
}

Vec3f set_colour(const JsonView& v, const char* key, Vec3f fallback) {
  if (!v.has(key)) return fallback;
  const JsonView c = v.at(key);
  if (c.size() != 3) c.fail("expected three numbers");
  return {float(c.at(std::size_t(0)).number(0, 1)), float(c.at(std::size_t(1)).number(0, 1)),
          float(c.at(std::size_t(2)).number(0, 1))};
}

double set_number(const JsonView& v, const char* key, double def, double lo, double hi) {
  return v.has(key) ? v.at(key).number(lo, hi) : def;
}

unsigned set_seed(const JsonView& v) {
  return v.has("seed") ? unsigned(v.at("seed").integer(0, 1 << 30)) : 1u;
}

}  // namespace wc
