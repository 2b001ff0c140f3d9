// The `rocks` set piece (docs/scenes.md "Set pieces"): boulders half sunk along a line, each
// crossing its waterline so it stands out of the water (or the bank) it sits in. The line is a
// water surface's footprint edge (`surface`; `offset` moves it outwards, negative: into the
// water), a circle (`circle` [x, y, r]: round a spring), or given `positions` [[x, y], ...].
// The waterline is the surface's rest level there (a strip's local height), or `z`.
// Each rock is one closed solid: an icosphere of `detail` subdivisions whose radius varies by
// 3-D value noise (fBm over the sphere, no seam), cut by a few random planes (the flat facets
// of split stone), squashed to `height` of its width, turned about z and sunk by `sink` of its
// height. Placement: random points on the line, each kept where it clears the rocks already
// placed ((r_i + r_j) * 0.85 apart), until `count` stand or no room is left; deterministic in
// `seed`. Texture: stone fBm between `color` and `color2`, mapped from above with a shear so
// the sides vary too.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <random>

#include "author/set_piece_kinds.h"
#include "core/json_io.h"

namespace wc {

namespace {

struct Rock {
  double x, y, r, wl;  // centre, radius (in xy), waterline
};

double hash3(std::int64_t x, std::int64_t y, std::int64_t z, unsigned seed) {
  std::uint64_t h =
      std::uint64_t(x) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
      std::uint64_t(z) * 0x94D049BB133111EBull ^ (std::uint64_t(seed) + 1) * 0x165667B19E3779F9ull;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  return double(h >> 11) * (1.0 / 9007199254740992.0);
}

// Smooth 3-D value noise in [0, 1].
double noise3(double x, double y, double z, unsigned seed) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy), iz = std::int64_t(fz);
  auto s = [](double t) { return t * t * (3 - 2 * t); };
  const double u = s(x - fx), v = s(y - fy), w = s(z - fz);
  double c[2][2][2];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) c[k][j][i] = hash3(ix + i, iy + j, iz + k, seed);
  auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  const double y0 = lerp(lerp(c[0][0][0], c[0][0][1], u), lerp(c[0][1][0], c[0][1][1], u), v);
  const double y1 = lerp(lerp(c[1][0][0], c[1][0][1], u), lerp(c[1][1][0], c[1][1][1], u), v);
  return lerp(y0, y1, w);
}

// The unit icosphere of `detail` subdivisions (welded, counter-clockwise seen from outside).
void icosphere(int detail, std::vector<Vec3d>& p, std::vector<std::array<int, 3>>& t) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  p = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
       {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  t = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
       {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
       {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  auto unit = [](Vec3d v) {
    const double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return Vec3d{v.x / l, v.y / l, v.z / l};
  };
  for (Vec3d& v : p) v = unit(v);
  for (int d = 0; d < detail; ++d) {
    std::map<std::pair<int, int>, int> mid;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Vec3d &pa = p[std::size_t(a)], &pb = p[std::size_t(b)];
      p.push_back(unit({pa.x + pb.x, pa.y + pb.y, pa.z + pb.z}));
      return mid[key] = int(p.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : t) {
      const int ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    t = std::move(next);
  }
}

// One rock's vertices (world) from the unit sphere `unit_p`: noise, facets, squash, turn, place.
void shape_rock(const Rock& k, double height, double sink, std::mt19937& rng,
                const std::vector<Vec3d>& unit_p, std::vector<Vec3d>& out) {
  std::uniform_real_distribution<double> U(0, 1);
  const unsigned nseed = unsigned(rng() & 0x3fffffff);
  struct Cut {
    Vec3d n;
    double d;
  };
  std::vector<Cut> cuts(3 + std::size_t(rng() % 3));
  for (Cut& c : cuts) {
    const double az = 2 * std::numbers::pi * U(rng), el = std::asin(2 * U(rng) - 1);
    c.n = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    c.d = 0.5 + 0.3 * U(rng);
  }
  const double sx = 0.85 + 0.3 * U(rng), sy = 0.85 + 0.3 * U(rng);
  const double yaw = 2 * std::numbers::pi * U(rng), cy = std::cos(yaw), sn = std::sin(yaw);
  const double h = height * 2 * k.r, zc = k.wl - sink * h + h / 2;
  out.clear();
  for (const Vec3d& u : unit_p) {
    double rad = 0, amp = 0.5, f = 1.6, norm = 0;
    for (int o = 0; o < 3; ++o, amp *= 0.5, f *= 2.1) {
      rad += amp * noise3(u.x * f + 11.3, u.y * f - 3.7, u.z * f + 5.1, nseed + unsigned(o));
      norm += amp;
    }
    Vec3d q{u.x * (0.68 + 0.64 * rad / norm), u.y * (0.68 + 0.64 * rad / norm),
            u.z * (0.68 + 0.64 * rad / norm)};
    for (const Cut& c : cuts) {
      const double e = q.x * c.n.x + q.y * c.n.y + q.z * c.n.z - c.d;
      if (e > 0) q = {q.x - e * c.n.x, q.y - e * c.n.y, q.z - e * c.n.z};
    }
    const double x = q.x * sx * k.r, y = q.y * sy * k.r;
    out.push_back({k.x + cy * x - sn * y, k.y + sn * x + cy * y, zc + q.z * h / 2});
  }
}

double pair_number(const JsonView& l, std::size_t i, double lo, double hi) {
  return l.at(i).number(lo, hi);
}

}  // namespace

SetPieceMesh make_set_rocks(const JsonView& v, const Footprint* fp, const std::string& name) {
  v.allow_keys({"type", "surface", "circle", "positions", "offset", "count", "size", "height",
                "sink", "z", "detail", "color", "color2", "specular", "roughness", "seed"});
  const int given = int(v.has("circle")) + int(v.has("positions"));
  if (given > 1) v.at("positions").fail("give circle or positions, not both");
  if (given == 0 && !fp) v.fail("missing key 'surface', 'circle' or 'positions'");
  if (fp && v.has("z")) v.at("z").fail("not with surface (its rest level is the waterline)");
  if (!fp && !v.has("z")) v.fail("missing key 'z' (the waterline; or name a surface)");
  if (given && v.has("offset")) v.at("offset").fail("only along a surface's edge");
  double smin = 0.12, smax = 0.3;
  if (v.has("size")) {
    const JsonView s = v.at("size");
    if (s.size() != 2) s.fail("expected [min, max] radii");
    smin = pair_number(s, 0, 1e-4, 1e4), smax = pair_number(s, 1, 1e-4, 1e4);
    if (smax < smin) s.fail("max below min");
  }
  const double height = set_number(v, "height", 0.6, 0.05, 4);
  const double sink = set_number(v, "sink", 0.35, 0, 0.95);
  const double offset = set_number(v, "offset", 0, -1e4, 1e4);
  const int count = v.has("count") ? v.at("count").integer(1, 10000) : 12;
  const int detail = v.has("detail") ? v.at("detail").integer(0, 5) : 3;
  const double z = fp ? fp->rest : v.at("z").number(-1e6, 1e6);
  const unsigned seed = set_seed(v);
  std::mt19937 rng(seed * 2654435761u + 12345u);
  std::uniform_real_distribution<double> U(0, 1);

  // The line, as a distance from it (and the waterline at a point), and a box round it.
  double cx = 0, cy = 0, cr = 0;
  if (v.has("circle")) {
    const JsonView c = v.at("circle");
    if (c.size() != 3) c.fail("expected [x, y, r]");
    cx = pair_number(c, 0, -1e6, 1e6), cy = pair_number(c, 1, -1e6, 1e6);
    cr = pair_number(c, 2, 1e-4, 1e6);
  }
  std::vector<Rock> rocks;
  auto clear_of_others = [&](const Rock& k) {
    for (const Rock& o : rocks)
      if (std::hypot(o.x - k.x, o.y - k.y) < 0.85 * (o.r + k.r)) return false;
    return true;
  };
  auto radius = [&] { return smin + (smax - smin) * U(rng); };
  if (v.has("positions")) {
    const JsonView l = v.at("positions");
    if (l.size() == 0) l.fail("expected at least one [x, y]");
    for (std::size_t i = 0; i < l.size(); ++i) {
      const JsonView p = l.at(i);
      if (p.size() != 2) p.fail("expected [x, y]");
      rocks.push_back({pair_number(p, 0, -1e6, 1e6), pair_number(p, 1, -1e6, 1e6), radius(), z});
    }
    if (v.has("count")) v.at("count").fail("not with positions (one rock each)");
  } else {
    std::array<double, 4> box{cx - cr, cy - cr, cx + cr, cy + cr};
    if (!v.has("circle")) {
      box = fp->bounds();
      box = {box[0] - offset, box[1] - offset, box[2] + offset, box[3] + offset};
    }
    for (long tries = 0; tries < 4000L * count && int(rocks.size()) < count; ++tries) {
      Rock k{box[0] - smax + (box[2] - box[0] + 2 * smax) * U(rng),
             box[1] - smax + (box[3] - box[1] + 2 * smax) * U(rng), radius(), z};
      double off;
      if (v.has("circle")) {
        off = std::hypot(k.x - cx, k.y - cy) - cr;
      } else {
        double rest_here = z;
        off = fp->signed_distance(k.x, k.y, &rest_here) - offset;
        k.wl = rest_here;
      }
      if (std::fabs(off) < 0.3 * k.r && clear_of_others(k)) rocks.push_back(k);
    }
    if (rocks.empty()) v.fail("no rock fits along the line (check size and offset)");
  }

  std::vector<Vec3d> unit_p, world;
  std::vector<std::array<int, 3>> unit_t;
  icosphere(detail, unit_p, unit_t);
  SetPieceMesh m;
  m.name = name;
  m.closed = true;
  m.specular = set_colour(v, "specular", {0, 0, 0});
  m.roughness = float(set_number(v, "roughness", 0.85, 0.01, 1));
  for (const Rock& k : rocks) {
    shape_rock(k, height, sink, rng, unit_p, world);
    const int base = int(m.position.size());
    for (const Vec3d& p : world) m.position.push_back({float(p.x), float(p.y), float(p.z)});
    for (const auto& t : unit_t) m.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
  // Texture coordinates from above, sheared by height (the sides vary), over the piece's box.
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (const Vec3f& p : m.position) {
    x0 = std::min(x0, p.x + 0.7f * p.z), x1 = std::max(x1, p.x + 0.7f * p.z);
    y0 = std::min(y0, p.y + 0.5f * p.z), y1 = std::max(y1, p.y + 0.5f * p.z);
  }
  const float span = std::max({x1 - x0, y1 - y0, 1e-6f});
  for (const Vec3f& p : m.position)
    m.uv.push_back({(p.x + 0.7f * p.z - x0) / span, (p.y + 0.5f * p.z - y0) / span});
  set_vertex_normals(m);
  const Vec3f c1 = set_colour(v, "color", {0.5f, 0.48f, 0.45f});
  const Vec3f c2 = set_colour(v, "color2", {0.27f, 0.26f, 0.24f});
  // About 2 cm a texel on a few metres of rocks: a finer map where the piece is large.
  const int T = span > 8 ? 1024 : 512;
  const double cells = span / 0.25;  // the coarse grain: about 25 cm
  m.texture = {T, T, std::vector<Vec3f>(std::size_t(T) * T)};
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double fx = cells * x / T, fy = cells * y / T;
      const double n = 0.6 * fbm(fx, fy, 4, seed) + 0.4 * fbm(6 * fx, 6 * fy, 2, seed + 5);
      const float f = float(std::clamp((n - 0.28) / 0.44, 0.0, 1.0));
      m.texture.texels[std::size_t(y) * T + x] = c2 + (c1 - c2) * f;
    }
  return m;
}

}  // namespace wc
