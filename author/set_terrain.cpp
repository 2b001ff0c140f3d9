// The `terrain` set piece (docs/scenes.md "Set pieces"): a height field over the footprints'
// bounds plus `margin`, whose channel, banks and hills follow one or more water surfaces'
// footprints (a strip's river bed, a lake's shore). With sd the signed distance to the nearest
// footprint's edge (negative inside) and r the rest level there (a strip's local height):
//   bed      r - depth                      for sd <= -inset - bank_width
//   bank     rising smoothly to r + bank_height over bank_width, reached at sd = -inset
//   land     r + bank_height + hills (fBm, growing over hill_scale) beyond it
// so the bank stands above the rest level before the footprint ends, all along it. Textured:
// bed, bank and grass colours by height above the rest level, with fBm variation.
#include <algorithm>
#include <cmath>

#include "author/set_piece_kinds.h"
#include "core/json_io.h"

namespace wc {

namespace {

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

struct Terrain {
  const std::vector<Footprint>& fps;
  const std::vector<double>& insets;  // per footprint
  double bank_height, bank_width, depth, hills, hill_scale;
  unsigned seed;
  // The distance to the nearest footprint's bank top (its edge moved in by its inset: negative
  // inside) and that footprint's rest level at (x, y). Between footprints a smooth minimum of
  // the distances (polynomial, over hill_scale / 2) and a rest level blended by distance, so
  // the land between them has no crease or step; within a bank's width of a footprint both are
  // that footprint's own (the smooth minimum is the plain one where the other footprints lie
  // more than hill_scale / 2 away).
  double sd(double x, double y, double& rest) const {
    double best = 1e300, sm = 1e300, near_rest = fps.front().rest, wsum = 0, rsum = 0;
    const double k = 0.5 * hill_scale;
    for (std::size_t i = 0; i < fps.size(); ++i) {
      double r = fps[i].rest;
      const double d = fps[i].signed_distance(x, y, &r) + insets[i];
      if (d < best) best = d, near_rest = r;
      const double h = std::clamp(0.5 + 0.5 * (d - sm) / k, 0.0, 1.0);
      sm = sm > 1e299 ? d : d * (1 - h) + sm * h - k * h * (1 - h);
      const double w = 1 / std::pow(std::max(d, 1e-3), 4.0);
      wsum += w, rsum += w * r;
    }
    // Weights 1/d^4 (d at least 1e-3): on and inside a footprint its own rest level to 1e-12.
    rest = wsum > 0 ? rsum / wsum : near_rest;
    return best > 0 ? std::max(0.0, sm) : best;
  }
  double height(double x, double y, double& rest, double& s) const {
    s = sd(x, y, rest);
    const double a = -bank_width;
    const double bed = rest - depth * (1 - 0.15 * fbm(x * 1.7, y * 1.7, 3, seed + 3));
    const double top = rest + bank_height;
    double z = bed + (top - bed) * smoothstep(a, 0, s);
    if (s > 0)
      z += hills * smoothstep(0, hill_scale, s) * fbm(x / hill_scale, y / hill_scale, 4, seed);
    return z;
  }
};

}  // namespace

SetPieceMesh make_set_terrain(const JsonView& v, const std::vector<Footprint>& fps,
                              const std::vector<double>& insets, const std::string& name) {
  v.allow_keys({"type", "surface", "surfaces", "inset", "bank_height", "bank_width", "depth",
                "hills", "hill_scale", "margin", "resolution", "color", "bank_color", "bed_color",
                "specular", "roughness", "seed"});
  const double bank_height = set_number(v, "bank_height", 0.2, 1e-6, 1e6);
  const double bank_width = set_number(v, "bank_width", 0.3, 1e-6, 1e6);
  const double depth = set_number(v, "depth", 0.4, 1e-6, 1e6);
  const double hills = set_number(v, "hills", 0.4, 0, 1e6);
  const double hill_scale = set_number(v, "hill_scale", 2.0, 1e-3, 1e6);
  const double margin = set_number(v, "margin", 2.0, 0, 1e6);
  const double res = set_number(v, "resolution", 16, 0.01, 1e4);
  const Vec3f grass = set_colour(v, "color", {0.22f, 0.36f, 0.13f});
  const Vec3f bank = set_colour(v, "bank_color", {0.40f, 0.31f, 0.21f});
  const Vec3f bedc = set_colour(v, "bed_color", {0.52f, 0.46f, 0.34f});
  const unsigned seed = set_seed(v);
  const Terrain tr{fps, insets, bank_height, bank_width, depth, hills, hill_scale, seed};

  std::array<double, 4> bb{1e300, 1e300, -1e300, -1e300};
  for (const Footprint& f : fps) {
    const auto b = f.bounds();
    bb = {std::min(bb[0], b[0]), std::min(bb[1], b[1]), std::max(bb[2], b[2]),
          std::max(bb[3], b[3])};
  }
  bb = {bb[0] - margin, bb[1] - margin, bb[2] + margin, bb[3] + margin};
  const double ex = bb[2] - bb[0], ey = bb[3] - bb[1];
  const double nxd = std::ceil(ex * res) + 1, nyd = std::ceil(ey * res) + 1;
  if (nxd * nyd > 4e6)
    v.at("resolution")
        .fail("gives " + std::to_string(long(nxd * nyd)) + " points (at most 4e6): lower it");
  const int nx = int(nxd), ny = int(nyd);

  SetPieceMesh m;
  m.name = name;
  m.specular = set_colour(v, "specular", {0, 0, 0});
  m.roughness = float(set_number(v, "roughness", 0.9, 0.01, 1));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = bb[0] + ex * i / (nx - 1), y = bb[1] + ey * j / (ny - 1);
      double r = 0, s = 0;
      const double z = tr.height(x, y, r, s);
      m.position.push_back({float(x), float(y), float(z)});
      m.uv.push_back({float(double(i) / (nx - 1)), float(double(j) / (ny - 1))});
    }
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = j * nx + i, b = a + 1, c = a + nx + 1, d = a + nx;  // x right, y up
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  set_vertex_normals(m);
  // The colour by height above the local rest level: the wet bed, the earth bank, the grass
  // above it; fBm blotches and grain on each.
  const int T = int(std::clamp(std::max(ex, ey) * 48, 64.0, 1024.0));
  m.texture = {T, T, std::vector<Vec3f>(std::size_t(T) * T)};
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double px = bb[0] + ex * (x + 0.5) / T, py = bb[3] - ey * (y + 0.5) / T;  // row 0: top
      double r = 0, s = 0;
      const double z = tr.height(px, py, r, s), h = z - r;
      const double wet = smoothstep(0.3 * bank_height, -0.05 * bank_height, h);
      const double green = smoothstep(0.6 * bank_height, 1.0 * bank_height, h);
      Vec3f c = bank + (grass - bank) * float(green);
      c = c + (bedc - c) * float(wet);
      const double n = 0.75 + 0.5 * (0.6 * fbm(px * 3, py * 3, 4, seed + 11) +
                                     0.4 * fbm(px * 25, py * 25, 2, seed + 13));
      m.texture.texels[std::size_t(y) * T + x] = c * float(n);
    }
  return m;
}

}  // namespace wc
