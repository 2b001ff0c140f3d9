// The `basin` set piece (docs/scenes.md "Set pieces"): walls and a floor round a rectangle,
// disc or ring footprint (a ring's outer edge; its hole is a pillar's), one closed solid. The
// wall's inner face stands `inset` inside the footprint's edge (the water meets the wall before its
// footprint ends) and its top lies `height` above the rest level all round; the floor lies `depth`
// below it; the wall is `thickness` thick, and its outer face goes down to `base` below the floor.
// Faces: coping (top), inner wall, floor, outer wall, bottom; counter-clockwise seen from outside.
// Textured stone: fBm variation between `color` and `color2`.
#include <algorithm>
#include <cmath>

#include "author/set_piece_kinds.h"
#include "core/json_io.h"

namespace wc {

namespace {

using Loop = std::vector<std::array<double, 2>>;

struct Builder {
  SetPieceMesh& m;
  int vertex(double x, double y, double z, float u, float v) {
    m.position.push_back({float(x), float(y), float(z)});
    m.uv.push_back({u, v});
    return int(m.position.size()) - 1;
  }
  // Triangle a, b, c turned to face `want`.
  void tri(int a, int b, int c, const Vec3f& want) {
    const Vec3f n = cross(m.position[std::size_t(b)] - m.position[std::size_t(a)],
                          m.position[std::size_t(c)] - m.position[std::size_t(a)]);
    if (dot(n, want) >= 0)
      m.triangles.push_back({a, b, c});
    else
      m.triangles.push_back({a, c, b});
  }
};

double perimeter(const Loop& l) {
  double s = 0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const auto& a = l[i];
    const auto& b = l[(i + 1) % l.size()];
    s += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  return s;
}

// A vertical band over loop l from z0 up to z1, facing away from (cx, cy) (outward) or towards it.
void wall(Builder& b, const Loop& l, double z0, double z1, double zb, double zt, double cx,
          double cy, bool outward) {
  const double P = perimeter(l);
  double s = 0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const auto& p = l[i];
    const auto& q = l[(i + 1) % l.size()];
    const double len = std::hypot(q[0] - p[0], q[1] - p[1]);
    const float u0 = float(s / P), u1 = float((s + len) / P);
    s += len;
    auto v = [&](double z) { return float((z - zb) / (zt - zb)); };
    const int a = b.vertex(p[0], p[1], z0, u0, v(z0)), c = b.vertex(q[0], q[1], z0, u1, v(z0));
    const int d = b.vertex(q[0], q[1], z1, u1, v(z1)), e = b.vertex(p[0], p[1], z1, u0, v(z1));
    const double mx = 0.5 * (p[0] + q[0]) - cx, my = 0.5 * (p[1] + q[1]) - cy;
    const Vec3f want = Vec3f{float(mx), float(my), 0} * (outward ? 1.f : -1.f);
    b.tri(a, c, d, want);
    b.tri(a, d, e, want);
  }
}

// The horizontal band between loops `out` and `in` (same point count) at z, facing up.
void ring(Builder& b, const Loop& out, const Loop& in, double z, const std::array<double, 4>& bb) {
  auto uv = [&](const std::array<double, 2>& p, int& k) {
    k = b.vertex(p[0], p[1], z, float((p[0] - bb[0]) / (bb[2] - bb[0])),
                 float((p[1] - bb[1]) / (bb[3] - bb[1])));
  };
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::size_t j = (i + 1) % out.size();
    int a, c, d, e;
    uv(out[i], a), uv(out[j], c), uv(in[j], d), uv(in[i], e);
    b.tri(a, c, d, {0, 0, 1});
    b.tri(a, d, e, {0, 0, 1});
  }
}

// The polygon l at z (convex: a fan from its centre), facing up or down.
void cap(Builder& b, const Loop& l, double z, double cx, double cy, bool up,
         const std::array<double, 4>& bb) {
  auto uv = [&](double x, double y) {
    return b.vertex(x, y, z, float((x - bb[0]) / (bb[2] - bb[0])),
                    float((y - bb[1]) / (bb[3] - bb[1])));
  };
  const int c = uv(cx, cy);
  for (std::size_t i = 0; i < l.size(); ++i) {
    const std::size_t j = (i + 1) % l.size();
    b.tri(c, uv(l[i][0], l[i][1]), uv(l[j][0], l[j][1]), {0, 0, up ? 1.f : -1.f});
  }
}

}  // namespace

SetPieceMesh make_set_basin(const JsonView& v, const Footprint& fp, const std::string& name) {
  v.allow_keys({"type", "surface", "inset", "height", "thickness", "depth", "base", "segments",
                "color", "color2", "specular", "roughness", "seed"});
  // A ring: the walls round its outer edge (its hole is a pillar's, set_pillar.cpp).
  if (fp.kind == BaseKind::Strip)
    v.at("surface").fail("a basin needs a rectangle, disc or ring surface");
  const double size = fp.kind == BaseKind::Rectangle ? std::min(fp.hx, fp.hy) : fp.r_out;
  const double inset = set_number(v, "inset", 0.05, 0, 1e6);
  if (!(inset < size)) v.at("inset").fail("must be less than the footprint's half size");
  const double height = set_number(v, "height", 0.15, 1e-6, 1e6);
  const double thickness = set_number(v, "thickness", 0.2, 1e-6, 1e6);
  if (!(thickness > inset)) v.at("thickness").fail("must exceed inset (the wall covers the edge)");
  const double depth = set_number(v, "depth", 0.5, 1e-6, 1e6);
  const double base = set_number(v, "base", 0.1, 1e-6, 1e6);
  const int segments = v.has("segments") ? v.at("segments").integer(8, 4096) : 96;
  const Vec3f c1 = set_colour(v, "color", {0.56f, 0.53f, 0.48f});
  const Vec3f c2 = set_colour(v, "color2", {0.38f, 0.36f, 0.33f});
  const unsigned seed = set_seed(v);

  SetPieceMesh m;
  m.name = name;
  m.closed = true;
  m.specular = set_colour(v, "specular", {0, 0, 0});
  m.roughness = float(set_number(v, "roughness", 0.8, 0.01, 1));
  // The inner face stands `inset` inside the edge; on a disc or ring the polygon's edges (not just
  // its corners) stay inside: its corners lie at r / cos(pi / n).
  const double k = fp.kind != BaseKind::Rectangle ? 1 / std::cos(3.14159265358979 / segments) : 1;
  const double r_in = fp.kind != BaseKind::Rectangle ? (fp.r_out - inset) * k - fp.r_out : -inset;
  const Loop in = fp.outline(r_in, segments);
  const Loop out =
      fp.outline(fp.kind != BaseKind::Rectangle ? (fp.r_out - inset + thickness) * k - fp.r_out
                                                : -inset + thickness,
                 segments);
  const double zt = fp.rest + height, zf = fp.rest - depth, zb = zf - base;
  std::array<double, 4> bb{1e300, 1e300, -1e300, -1e300};
  for (const auto& p : out)
    bb = {std::min(bb[0], p[0]), std::min(bb[1], p[1]), std::max(bb[2], p[0]),
          std::max(bb[3], p[1])};
  Builder b{m};
  ring(b, out, in, zt, bb);                          // coping
  wall(b, in, zf, zt, zb, zt, fp.cx, fp.cy, false);  // inner wall, facing the water
  cap(b, in, zf, fp.cx, fp.cy, true, bb);            // floor
  wall(b, out, zb, zt, zb, zt, fp.cx, fp.cy, true);  // outer wall
  cap(b, out, zb, fp.cx, fp.cy, false, bb);          // bottom
  set_vertex_normals(m);  // faces have their own vertices: flat per face group
  // Stone: large blotches and fine grain between the two colours.
  const int T = 256;
  m.texture = {T, T, std::vector<Vec3f>(std::size_t(T) * T)};
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double u = double(x) / T, w = double(y) / T;
      const double n = 0.7 * fbm(6 * u, 6 * w, 4, seed) + 0.3 * fbm(40 * u, 40 * w, 2, seed + 9);
      const float f = float(std::clamp((n - 0.3) / 0.4, 0.0, 1.0));
      m.texture.texels[std::size_t(y) * T + x] = c2 + (c1 - c2) * f;
    }
  return m;
}

}  // namespace wc
