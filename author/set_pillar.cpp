// The `pillar` set piece (docs/scenes.md "Set pieces"): a closed upright cylinder (a polygon
// of `segments` sides). Round a ring surface (`surface`) it fills the ring's hole: its face
// `inset` outside the ring's inner edge (in the water, which meets it before the footprint
// ends), its top `height` above the rest level, its foot `depth` below it. Free standing
// (`position` [x, y], `radius`, `top`, `bottom`): where it is put. Textured stone.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "author/set_piece_kinds.h"
#include "core/json_io.h"

namespace wc {

SetPieceMesh make_set_pillar(const JsonView& v, const Footprint* fp, const std::string& name) {
  v.allow_keys({"type", "surface", "position", "radius", "top", "bottom", "inset", "height",
                "depth", "segments", "color", "color2", "specular", "roughness", "seed"});
  const int segments = v.has("segments") ? v.at("segments").integer(8, 4096) : 64;
  double cx, cy, r, top, bottom;
  if (fp) {
    if (fp->kind != BaseKind::Ring || !(fp->r_in > 0))
      v.at("surface").fail("a pillar round a surface needs a ring surface");
    for (const char* k : {"position", "radius", "top", "bottom"})
      if (v.has(k)) v.at(k).fail("not with surface (the ring places the pillar)");
    const double inset = set_number(v, "inset", 0.05, 0, 1e6);
    if (!(inset < fp->r_out - fp->r_in)) v.at("inset").fail("must be less than the ring's width");
    // The polygon's edges (not only its corners) at r_in + inset.
    cx = fp->cx, cy = fp->cy;
    r = (fp->r_in + inset) / std::cos(std::numbers::pi / segments);
    top = fp->rest + set_number(v, "height", 0.3, 1e-6, 1e6);
    bottom = fp->rest - set_number(v, "depth", 0.5, 1e-6, 1e6);
  } else {
    for (const char* k : {"inset", "height", "depth"})
      if (v.has(k)) v.at(k).fail("only with surface (a pillar in a ring's hole)");
    const JsonView p = v.at("position");
    if (p.size() != 2) p.fail("expected [x, y]");
    cx = p.at(std::size_t(0)).number(-1e6, 1e6), cy = p.at(std::size_t(1)).number(-1e6, 1e6);
    r = v.at("radius").number(1e-6, 1e6);
    top = v.at("top").number(-1e6, 1e6);
    bottom = v.has("bottom") ? v.at("bottom").number(-1e6, 1e6) : top - 2;
    if (!(bottom < top)) v.at("bottom").fail("must lie below top");
  }
  const Vec3f c1 = set_colour(v, "color", {0.62f, 0.6f, 0.56f});
  const Vec3f c2 = set_colour(v, "color2", {0.45f, 0.43f, 0.4f});
  const unsigned seed = set_seed(v);
  SetPieceMesh m;
  m.name = name;
  m.closed = true;
  m.specular = set_colour(v, "specular", {0, 0, 0});
  m.roughness = float(set_number(v, "roughness", 0.8, 0.01, 1));
  auto add = [&](double x, double y, double z, float u, float w) {
    m.position.push_back({float(x), float(y), float(z)});
    m.uv.push_back({u, w});
    return int(m.position.size()) - 1;
  };
  const double step = 2 * std::numbers::pi / segments;
  for (int i = 0; i < segments; ++i) {  // the side, outward
    const double t0 = i * step, t1 = (i + 1) * step;
    const float u0 = float(i) / segments, u1 = float(i + 1) / segments;
    const int a = add(cx + r * std::cos(t0), cy + r * std::sin(t0), bottom, u0, 0);
    const int b = add(cx + r * std::cos(t1), cy + r * std::sin(t1), bottom, u1, 0);
    const int c = add(cx + r * std::cos(t1), cy + r * std::sin(t1), top, u1, 1);
    const int d = add(cx + r * std::cos(t0), cy + r * std::sin(t0), top, u0, 1);
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  }
  for (const double z : {top, bottom}) {  // the caps: up at the top, down at the foot
    const int c = add(cx, cy, z, 0.5f, 0.5f);
    for (int i = 0; i < segments; ++i) {
      const double t0 = i * step, t1 = (i + 1) * step;
      const int a = add(cx + r * std::cos(t0), cy + r * std::sin(t0), z,
                        float(0.5 + 0.5 * std::cos(t0)), float(0.5 + 0.5 * std::sin(t0)));
      const int b = add(cx + r * std::cos(t1), cy + r * std::sin(t1), z,
                        float(0.5 + 0.5 * std::cos(t1)), float(0.5 + 0.5 * std::sin(t1)));
      if (z == top)
        m.triangles.push_back({c, a, b});
      else
        m.triangles.push_back({c, b, a});
    }
  }
  set_vertex_normals(m);
  const int T = 256;
  m.texture = {T, T, std::vector<Vec3f>(std::size_t(T) * T)};
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double n = 0.7 * fbm(6.0 * x / T, 6.0 * y / T, 4, seed) +
                       0.3 * fbm(40.0 * x / T, 40.0 * y / T, 2, seed + 9);
      const float f = float(std::clamp((n - 0.3) / 0.4, 0.0, 1.0));
      m.texture.texels[std::size_t(y) * T + x] = c2 + (c1 - c2) * f;
    }
  return m;
}

}  // namespace wc
