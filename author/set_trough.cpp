// The `trough` set piece (docs/scenes.md "Set pieces"): a slide's or flume's channel along a
// strip, one closed solid swept along the strip's centre line: a U whose inner walls stand
// `inset` inside the footprint's edges, `height` above the local rest level (the strip's
// height there, so it follows a descending slide), its inner floor `depth` below it, walls and
// floor `thickness` thick; closed by end caps. Textured like the basin (fBm stone or plastic
// between `color` and `color2`).
#include <algorithm>
#include <cmath>

#include "author/set_piece_kinds.h"
#include "core/json_io.h"

namespace wc {

SetPieceMesh make_set_trough(const JsonView& v, const Footprint& fp, const std::string& name) {
  v.allow_keys({"type", "surface", "inset", "height", "thickness", "depth", "color", "color2",
                "specular", "roughness", "seed"});
  if (fp.kind != BaseKind::Strip) v.at("surface").fail("a trough needs a strip surface");
  const double inset = set_number(v, "inset", 0.03, 0, 1e6);
  if (!(inset < fp.half_width)) v.at("inset").fail("must be less than the strip's half width");
  const double height = set_number(v, "height", 0.12, 1e-6, 1e6);
  const double thickness = set_number(v, "thickness", 0.06, 1e-6, 1e6);
  if (!(thickness > inset)) v.at("thickness").fail("must exceed inset (the wall covers the edge)");
  const double depth = set_number(v, "depth", 0.08, 1e-6, 1e6);
  const Vec3f c1 = set_colour(v, "color", {0.75f, 0.22f, 0.12f});
  const Vec3f c2 = set_colour(v, "color2", {0.62f, 0.18f, 0.10f});
  const unsigned seed = set_seed(v);

  // The U's outline in (across, up) about the centre line at the rest level, counter-clockwise.
  const double ai = fp.half_width - inset, ao = ai + thickness;
  const double top = height, floor = -depth, bottom = -depth - thickness;
  const double U[8][2] = {{-ao, bottom}, {ao, bottom}, {ao, top},  {ai, top},
                          {ai, floor},   {-ai, floor}, {-ai, top}, {-ao, top}};
  const std::vector<Vec3d>& L = fp.line;
  const int n = int(L.size());
  SetPieceMesh m;
  m.name = name;
  m.closed = true;
  m.specular = set_colour(v, "specular", {0, 0, 0});
  m.roughness = float(set_number(v, "roughness", 0.5, 0.01, 1));
  // Arc length for the texture's u.
  std::vector<double> s(std::size_t(n), 0.0);
  for (int i = 1; i < n; ++i)
    s[std::size_t(i)] = s[std::size_t(i - 1)] + length(L[std::size_t(i)] - L[std::size_t(i - 1)]);
  auto across = [&](int i) {
    const Vec3d a = L[std::size_t(std::max(0, i - 1))], b = L[std::size_t(std::min(n - 1, i + 1))];
    const Vec3d t = normalize(Vec3d{b.x - a.x, b.y - a.y, 0}, Vec3d{1, 0, 0});
    return Vec3d{-t.y, t.x, 0};  // left of the travel direction
  };
  auto point = [&](int i, int k) {
    const Vec3d c = L[std::size_t(i)], a = across(i);
    return c + a * U[k][0] + Vec3d{0, 0, U[k][1]};
  };
  // The sides: for each outline edge k -> k+1 a band of quads along the line, own vertices
  // (flat across the U's corners).
  for (int k = 0; k < 8; ++k) {
    const int k1 = (k + 1) % 8;
    const int first = int(m.position.size());
    for (int i = 0; i < n; ++i) {
      for (int kk : {k, k1}) {
        const Vec3d p = point(i, kk);
        m.position.push_back(Vec3f(p));
        m.uv.push_back({float(s[std::size_t(i)] / std::max(1e-9, s.back())),
                        float((U[kk][1] - bottom) / (top - bottom))});
      }
    }
    for (int i = 0; i + 1 < n; ++i) {
      const int a = first + 2 * i, b = a + 1, c = a + 3, d = a + 2;  // k, k1 at i; k1, k at i+1
      // The outline is counter-clockwise in (across, up) with across to the left of travel,
      // so seen from outside a (k, i) -> b (k1, i) -> c (k1, i+1) runs counter-clockwise
      // (SetPieces.TroughFollowsADescendingStrip...: the volume comes out positive).
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  // End caps: the U as three convex quads (left wall, floor slab, right wall), facing back
  // at the start and forward at the end.
  const int quads[3][4] = {{0, 5, 6, 7}, {0, 1, 4, 5}, {1, 2, 3, 4}};
  for (int end : {0, n - 1}) {
    for (const auto& q : quads) {
      int id[4];
      for (int j = 0; j < 4; ++j) {
        m.position.push_back(Vec3f(point(end, q[j])));
        m.uv.push_back({float(end == 0 ? 0 : 1), float((U[q[j]][1] - bottom) / (top - bottom))});
        id[j] = int(m.position.size()) - 1;
      }
      if (end == 0) {  // facing back, against the travel
        m.triangles.push_back({id[0], id[2], id[1]});
        m.triangles.push_back({id[0], id[3], id[2]});
      } else {
        m.triangles.push_back({id[0], id[1], id[2]});
        m.triangles.push_back({id[0], id[2], id[3]});
      }
    }
  }
  set_vertex_normals(m);
  const int T = 256;
  m.texture = {T, T, std::vector<Vec3f>(std::size_t(T) * T)};
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double n1 = fbm(8.0 * x / T, 8.0 * y / T, 4, seed);
      const float f = float(std::clamp((n1 - 0.3) / 0.4, 0.0, 1.0));
      m.texture.texels[std::size_t(y) * T + x] = c2 + (c1 - c2) * f;
    }
  return m;
}

}  // namespace wc
