// Set pieces (author/set_pieces.h): the generated meshes' properties against the footprints
// they are built round, measured on the meshes themselves (vertical rays through the
// triangles, welded edges, the divergence-theorem volume).
#include "author/set_pieces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "author/author_test_util.h"
#include "author/scene.h"
#include "core/error.h"
#include "core/image_io_png.h"

namespace wc {
namespace {

constexpr double kPi = std::numbers::pi;

Scene scene_with(const test::TempDir& d, const std::string& surfaces, const std::string& set) {
  test::write_wave_patch(d.path / "p.patch", 24, 16, 2, 25);
  const Json j = Json::parse(R"({"sources": {"p": "p.patch"}, "surfaces": )" + surfaces +
                             R"(, "set": )" + set + "}");
  return parse_scene(j, d.path / "s.json", d.path);
}

// The highest (or lowest) z where the vertical line at (x, y) meets the mesh; false: no hit.
bool vertical_hit(const SetPieceMesh& m, double x, double y, bool highest, double& z) {
  bool any = false;
  for (const auto& t : m.triangles) {
    const Vec3f &a = m.position[std::size_t(t[0])], &b = m.position[std::size_t(t[1])],
                &c = m.position[std::size_t(t[2])];
    const double d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
    if (std::fabs(d) < 1e-14) continue;  // a vertical face
    const double l0 = ((b.y - c.y) * (x - c.x) + (c.x - b.x) * (y - c.y)) / d;
    const double l1 = ((c.y - a.y) * (x - c.x) + (a.x - c.x) * (y - c.y)) / d;
    const double l2 = 1 - l0 - l1;
    if (l0 < -1e-6 || l1 < -1e-6 || l2 < -1e-6) continue;  // float corners
    const double h = l0 * a.z + l1 * b.z + l2 * c.z;
    if (!any || (highest ? h > z : h < z)) z = h;
    any = true;
  }
  return any;
}

// Welded by position: every edge used once in each direction (a closed, consistently
// oriented surface).
bool watertight(const SetPieceMesh& m, std::string& why) {
  std::map<std::array<long long, 3>, int> id;
  std::vector<int> w(m.position.size());
  for (std::size_t i = 0; i < m.position.size(); ++i) {
    const Vec3f& p = m.position[i];
    const std::array<long long, 3> k{std::llround(p.x * 1e5), std::llround(p.y * 1e5),
                                     std::llround(p.z * 1e5)};
    w[i] = id.emplace(k, int(id.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++edges[{w[std::size_t(t[e])], w[std::size_t(t[(e + 1) % 3])]}];
  for (const auto& [e, n] : edges) {
    const auto back = edges.find({e.second, e.first});
    if (n != 1 || back == edges.end() || back->second != 1) {
      why = "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " used " +
            std::to_string(n) + " times, reversed " +
            std::to_string(back == edges.end() ? 0 : back->second);
      return false;
    }
  }
  return true;
}

double volume(const SetPieceMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += dot(Vec3d(m.position[std::size_t(t[0])]),
             cross(Vec3d(m.position[std::size_t(t[1])]), Vec3d(m.position[std::size_t(t[2])]))) /
         6;
  return v;
}

TEST(SetPieces, BasinRoundARectangleIsClosedAndItsWallTopsTheRestLevelAllRound) {
  test::TempDir d("wc_set_rect");
  const double yaw = 15 * kPi / 180, hx = 1.0, hy = 0.65, rest = 0.1;
  const Scene s = scene_with(
      d,
      R"([{"name": "pool", "source": "p", "base": {"type": "rectangle", "size": [2.0, 1.3]},
           "position": [1.8, 1.5, 0.1], "rotation": [0, 0, 15]}])",
      R"([{"type": "basin", "surface": "pool", "inset": 0.05, "height": 0.12,
           "thickness": 0.18, "depth": 0.3, "base": 0.1}])");
  const std::vector<SetPieceMesh> p = make_set_pieces(s);
  ASSERT_EQ(p.size(), 1u);
  const SetPieceMesh& m = p[0];
  std::string why;
  EXPECT_TRUE(m.closed);
  EXPECT_TRUE(watertight(m, why)) << why;
  // The solid's volume: the outer box (to the bottom) less the water's hollow (to the floor).
  const double ox = hx - 0.05 + 0.18, oy = hy - 0.05 + 0.18, ix = hx - 0.05, iy = hy - 0.05;
  const double expect = 4 * ox * oy * (0.12 + 0.3 + 0.1) - 4 * ix * iy * (0.12 + 0.3);
  EXPECT_NEAR(volume(m), expect, 1e-4 * expect);  // positive: the faces point outward
  // All round the footprint's edge the highest point is the wall's top, above the rest level;
  // well inside it the floor.
  auto world = [&](double lx, double ly) {
    return std::array<double, 2>{1.8 + std::cos(yaw) * lx - std::sin(yaw) * ly,
                                 1.5 + std::sin(yaw) * lx + std::cos(yaw) * ly};
  };
  for (int i = 0; i < 400; ++i) {
    const double f = (i + 0.5) / 100, side = std::floor(f), u = f - side;
    const double lx = side == 0   ? -hx + 2 * hx * u
                      : side == 1 ? hx
                      : side == 2 ? hx - 2 * hx * u
                                  : -hx;
    const double ly = side == 0   ? -hy
                      : side == 1 ? -hy + 2 * hy * u
                      : side == 2 ? hy
                                  : hy - 2 * hy * u;
    const auto q = world(lx, ly);
    double z = 0;
    ASSERT_TRUE(vertical_hit(m, q[0], q[1], true, z)) << lx << ", " << ly;
    EXPECT_NEAR(z, rest + 0.12, 1e-5) << "edge point " << lx << ", " << ly;
    const auto c = world(0.9 * lx * (hx - 0.1) / hx, 0.9 * ly * (hy - 0.1) / hy);
    ASSERT_TRUE(vertical_hit(m, c[0], c[1], true, z));
    EXPECT_NEAR(z, rest - 0.3, 1e-5) << "inside " << lx << ", " << ly;
  }
}

TEST(SetPieces, BasinRoundADiscIsClosedAndItsWallTopsTheRestLevelAllRound) {
  test::TempDir d("wc_set_disc");
  const Scene s =
      scene_with(d,
                 R"([{"name": "pond", "source": "p", "base": {"type": "disc", "radius": 0.9},
           "position": [-1.6, 1.6, 0.25]}])",
                 R"([{"type": "basin", "surface": "pond", "height": 0.3, "thickness": 0.18,
           "depth": 0.35, "segments": 64}])");
  const SetPieceMesh m = make_set_pieces(s).at(0);
  std::string why;
  EXPECT_TRUE(watertight(m, why)) << why;
  const double k = 1 / std::cos(kPi / 64);
  auto area = [&](double r) { return 0.5 * 64 * r * r * std::sin(2 * kPi / 64); };
  const double ri = 0.85 * k, ro = (0.85 + 0.18) * k;
  const double expect = area(ro) * (0.3 + 0.35 + 0.1) - area(ri) * (0.3 + 0.35);
  EXPECT_NEAR(volume(m), expect, 1e-4 * expect);
  for (int i = 0; i < 360; ++i) {
    const double t = 2 * kPi * (i + 0.37) / 360;
    for (double r : {0.9, 0.86}) {  // the footprint's edge, and just inside the inset
      double z = 0;
      ASSERT_TRUE(vertical_hit(m, -1.6 + r * std::cos(t), 1.6 + r * std::sin(t), true, z));
      EXPECT_NEAR(z, 0.25 + 0.3, 1e-5) << "angle " << t << ", radius " << r;
    }
    double z = 0;
    ASSERT_TRUE(vertical_hit(m, -1.6 + 0.8 * std::cos(t), 1.6 + 0.8 * std::sin(t), true, z));
    EXPECT_NEAR(z, 0.25 - 0.35, 1e-5) << "floor at angle " << t;
  }
}

// A curved strip (a river bend), the terrain round it: along the centre line the bed lies
// below the rest level; at both edges of the footprint the bank stands above it; and on each
// cross-section the lowest point lies inside the footprint (the channel follows the strip).
TEST(SetPieces, TerrainChannelAndBanksFollowAStrip) {
  test::TempDir d("wc_set_strip");
  const double rest = 0.2, hw = 0.5, inset = 0.05, bank = 0.25, depth = 0.4;
  const Scene s =
      scene_with(d,
                 R"([{"name": "river", "source": "p", "position": [0, 0, 0.2],
           "base": {"type": "strip", "curve": "catmull-rom", "width": 1.0,
                    "path": [[-3, -1], [-1, 0.8], [1, -0.6], [3, 0.5]]}}])",
                 R"([{"type": "terrain", "surface": "river", "inset": 0.05, "bank_height": 0.25,
           "bank_width": 0.3, "depth": 0.4, "hills": 0.5, "margin": 1, "resolution": 20}])");
  const SetPieceMesh m = make_set_pieces(s).at(0);
  EXPECT_FALSE(m.closed);
  // The centre line from the strip's own base grid (author/shape.h), independent of the piece.
  const SurfaceSettings& ss = s.surface_at(0);
  const BaseGrid g = make_base_grid(ss.base, 24, 16, "test");
  int sections = 0;
  for (int x = 2; x < g.width - 2; x += 2) {
    const Vec3d a = g.point.at(x, 0, g.width), b = g.point.at(x, g.height - 1, g.width);
    const Vec3d c = (a + b) * 0.5, across = normalize(b - a);
    ASSERT_NEAR(length(b - a), 2 * hw, 1e-3);
    double z = 0;
    ASSERT_TRUE(vertical_hit(m, c.x, c.y, true, z));
    EXPECT_LT(z, rest - 0.8 * depth) << "centre at column " << x;
    for (double side : {-1.0, 1.0}) {
      const Vec3d e = c + across * (side * hw);
      ASSERT_TRUE(vertical_hit(m, e.x, e.y, true, z));
      // Interpolated over the grid's cells: the profile is flat at the bank top within 1%.
      EXPECT_GT(z, rest + 0.99 * bank) << "edge " << side << " at column " << x;
    }
    double lowest = 1e9, at = 0;
    for (int k = -60; k <= 60; ++k) {
      const double o = 1.5 * hw * k / 60;
      const Vec3d q = c + across * o;
      if (vertical_hit(m, q.x, q.y, true, z) && z < lowest) lowest = z, at = o;
    }
    EXPECT_LT(std::fabs(at), hw - inset) << "column " << x << ": the lowest point " << at;
    ++sections;
  }
  EXPECT_GE(sections, 8);
}

// A slide's trough along a straight descending strip (z 1.2 -> 0.2 over 4 units): closed,
// the sheared prism's volume (the U's area times the horizontal length), and all along both
// edges of the footprint the wall's top at the local rest level + height, the floor at the
// centre at the local rest level - depth.
TEST(SetPieces, TroughFollowsADescendingStripAndItsWallsTopItsEdges) {
  test::TempDir d("wc_set_trough");
  const Scene s =
      scene_with(d,
                 R"([{"name": "slide", "source": "p",
           "base": {"type": "strip", "curve": "polyline", "width": 0.6,
                    "path": [[-2, 0, 1.2], [2, 0, 0.2]]}}])",
                 R"([{"type": "trough", "surface": "slide", "inset": 0.03, "height": 0.12,
           "thickness": 0.06, "depth": 0.08}])");
  const SetPieceMesh m = make_set_pieces(s).at(0);
  std::string why;
  EXPECT_TRUE(watertight(m, why)) << why;
  const double ai = 0.3 - 0.03, ao = ai + 0.06;
  const double area = 2 * ao * (0.12 + 0.08 + 0.06) - 2 * ai * (0.12 + 0.08);
  EXPECT_NEAR(volume(m), area * 4, 1e-4 * area * 4);
  for (int i = 1; i < 40; ++i) {
    const double x = -2 + 4.0 * i / 40, rest = 1.2 - 1.0 * i / 40;
    double z = 0;
    for (double y : {-0.3, 0.3}) {
      ASSERT_TRUE(vertical_hit(m, x, y, true, z)) << x << ", " << y;
      EXPECT_NEAR(z, rest + 0.12, 1e-5) << "edge at " << x << ", " << y;
    }
    ASSERT_TRUE(vertical_hit(m, x, 0, true, z));
    EXPECT_NEAR(z, rest - 0.08, 1e-5) << "floor at " << x;
  }
}

// A pillar in a ring pool's hole: closed, and its top `height` above the rest level over the
// ring's inner edge all round (the water meets it before the footprint ends).
TEST(SetPieces, PillarFillsARingsHole) {
  test::TempDir d("wc_set_pillar");
  const Scene s = scene_with(
      d,
      R"([{"name": "ring", "source": "p", "position": [0.5, -0.5, 0.3],
           "base": {"type": "ring", "inner_radius": 0.4, "outer_radius": 1.2}}])",
      R"([{"type": "pillar", "surface": "ring", "inset": 0.05, "height": 0.6, "depth": 0.5},
          {"type": "pillar", "position": [3, 3], "radius": 0.2, "top": 1}])");
  const std::vector<SetPieceMesh> p = make_set_pieces(s);
  ASSERT_EQ(p.size(), 2u);
  std::string why;
  for (const SetPieceMesh& m : p) EXPECT_TRUE(watertight(m, why)) << m.name << ": " << why;
  for (int i = 0; i < 360; ++i) {
    const double t = 2 * kPi * (i + 0.37) / 360;
    double z = 0;
    ASSERT_TRUE(vertical_hit(p[0], 0.5 + 0.44 * std::cos(t), -0.5 + 0.44 * std::sin(t), true, z));
    EXPECT_NEAR(z, 0.3 + 0.6, 1e-5) << "angle " << t;
    EXPECT_FALSE(vertical_hit(p[0], 0.5 + 0.47 * std::cos(t), -0.5 + 0.47 * std::sin(t), true, z))
        << "past the pillar's face at angle " << t;
  }
  double z = 0;
  ASSERT_TRUE(vertical_hit(p[1], 3, 3, true, z));
  EXPECT_NEAR(z, 1.0, 1e-6);
}

// Rocks (set_rocks.cpp) along a disc pond's edge, round a circle and at given points: each a
// closed solid crossing its waterline (part above the water, part below), standing on its line
// and clear of the others; the same seed gives the same rocks, another seed others.
TEST(SetPieces, RocksStandOnTheirLineAcrossTheWaterline) {
  test::TempDir d("wc_set_rocks");
  const double rest = 0.1, R = 1.2;
  const Scene s = scene_with(
      d,
      R"([{"name": "pond", "source": "p", "position": [0, 0, 0.1],
           "base": {"type": "disc", "radius": 1.2}}])",
      R"([{"type": "rocks", "surface": "pond", "count": 9, "size": [0.1, 0.2], "seed": 3},
          {"type": "rocks", "surface": "pond", "circle": [0.3, 0.2, 0.5], "count": 5,
           "size": [0.08, 0.1], "detail": 2},
          {"type": "rocks", "positions": [[3, 1], [4, -1]], "z": 0.5, "size": [0.3, 0.3],
           "height": 0.5, "sink": 0.4},
          {"type": "rocks", "surface": "pond", "count": 9, "size": [0.1, 0.2], "seed": 4}])");
  const std::vector<SetPieceMesh> p = make_set_pieces(s);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].name, "rocks1");
  std::string why;
  const std::size_t verts[] = {642, 162, 642};  // an icosphere's of 3, 2, 3 subdivisions
  const std::size_t count[] = {9, 5, 2};
  for (int k = 0; k < 3; ++k) {
    const SetPieceMesh& m = p[std::size_t(k)];
    EXPECT_TRUE(m.closed);
    EXPECT_TRUE(watertight(m, why)) << m.name << ": " << why;
    EXPECT_GT(volume(m), 0) << m.name << ": faces point outward";
    ASSERT_EQ(m.position.size(), verts[k] * count[k]) << m.name;
    EXPECT_EQ(m.uv.size(), m.position.size());
    std::vector<Vec3d> centre;
    for (std::size_t r = 0; r < count[k]; ++r) {
      Vec3d c{0, 0, 0};
      double zlo = 1e9, zhi = -1e9, xlo = 1e9, xhi = -1e9;
      for (std::size_t i = r * verts[k]; i < (r + 1) * verts[k]; ++i) {
        const Vec3f& q = m.position[i];
        c = c + Vec3d(q) * (1.0 / double(verts[k]));
        zlo = std::min(zlo, double(q.z)), zhi = std::max(zhi, double(q.z));
        xlo = std::min(xlo, double(q.x)), xhi = std::max(xhi, double(q.x));
      }
      const double wl = k == 2 ? 0.5 : rest;
      EXPECT_LT(zlo, wl - 0.02) << m.name << " rock " << r << " reaches below its waterline";
      EXPECT_GT(zhi, wl + 0.02) << m.name << " rock " << r << " stands out of the water";
      EXPECT_LT(xhi - xlo, 2 * 1.25 * 1.15 * (k == 0 ? 0.2 : k == 1 ? 0.1 : 0.3));
      centre.push_back(c);
    }
    for (std::size_t a = 0; a < centre.size(); ++a)
      for (std::size_t b = a + 1; b < centre.size(); ++b)
        EXPECT_GT(std::hypot(centre[a].x - centre[b].x, centre[a].y - centre[b].y), k == 2   ? 1.0
                                                                                    : k == 0 ? 0.12
                                                                                             : 0.09)
            << m.name << ": rocks " << a << " and " << b << " overlap";
    for (const Vec3d& c : centre) {
      // The shaped rock's centroid is within a fraction of its radius of its place on the line.
      if (k == 0) {
        EXPECT_NEAR(std::hypot(c.x, c.y), R, 0.3 * 0.2 + 0.25 * 0.2);
      } else if (k == 1) {
        EXPECT_NEAR(std::hypot(c.x - 0.3, c.y - 0.2), 0.5, 0.3 * 0.1 + 0.25 * 0.1);
      }
    }
    if (k == 2) {
      EXPECT_NEAR(centre[0].x, 3, 0.1);
      EXPECT_NEAR(centre[1].y, -1, 0.1);
    }
  }
  // Deterministic in seed: the same entries again give the same rocks, another seed others.
  const std::vector<SetPieceMesh> again = make_set_pieces(s);
  auto same = [](const std::vector<Vec3f>& a, const std::vector<Vec3f>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
    return true;
  };
  EXPECT_TRUE(same(again[0].position, p[0].position));
  EXPECT_FALSE(same(p[3].position, p[0].position));
}

TEST(SetPieces, WritesObjMtlAndTextures) {
  test::TempDir d("wc_set_obj");
  const Scene s =
      scene_with(d, R"([{"name": "pond", "source": "p", "base": {"type": "disc", "radius": 0.9}}])",
                 R"([{"type": "basin", "surface": "pond", "segments": 16},
          {"type": "terrain", "surface": "pond", "inset": -0.2, "margin": 0.5, "resolution": 8},
          {"model": "rock.obj"}])");
  test::write_obj(d.path / "rock.obj");
  const std::vector<SetPieceMesh> p = make_set_pieces(s);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "basin1");
  EXPECT_EQ(p[1].name, "terrain1");
  write_set_obj(p, d.path);
  std::ifstream in(d.path / "set.obj");
  std::string line;
  std::size_t v = 0, f = 0, vt = 0, vn = 0;
  while (std::getline(in, line)) {
    v += line.rfind("v ", 0) == 0, vt += line.rfind("vt ", 0) == 0;
    vn += line.rfind("vn ", 0) == 0, f += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(v, p[0].position.size() + p[1].position.size());
  EXPECT_EQ(vt, v);
  EXPECT_EQ(vn, v);
  EXPECT_EQ(f, p[0].triangles.size() + p[1].triangles.size());
  std::stringstream mtl;
  mtl << std::ifstream(d.path / "set.mtl").rdbuf();
  EXPECT_NE(mtl.str().find("map_Kd set_basin1.png"), std::string::npos);
  const PngPixels png = read_png(d.path / "set_terrain1.png");
  EXPECT_EQ(png.width, p[1].texture.width);
  EXPECT_EQ(png.channels, 3);
}

TEST(SetPieces, BadEntriesNameTheirKey) {
  test::TempDir d("wc_set_bad");
  const std::string disc =
      R"([{"name": "pond", "source": "p", "base": {"type": "disc", "radius": 0.9}}])";
  const std::string strip =
      R"([{"name": "r", "source": "p", "base": {"type": "strip", "path": [[0, 0], [2, 0]]}}])";
  const struct {
    std::string surfaces, set, message;
  } cases[] = {
      {disc, R"([{"type": "fence", "surface": "pond"}])",
       "set[0].type: unknown set piece 'fence' (known: basin, terrain, trough, pillar, rocks)"},
      {disc,
       R"([{"type": "rocks", "surface": "pond", "circle": [0, 0, 1], "positions": [[0, 0]]}])",
       "set[0].positions: give circle or positions, not both"},
      {disc, R"([{"type": "rocks", "surface": "pond", "size": [0.3, 0.1]}])",
       "set[0].size: max below min"},
      {disc, R"([{"type": "rocks", "surface": "pond", "z": 0.2}])", "set[0].z: not with surface"},
      {strip + "", R"([{"type": "rocks", "positions": [[0, 0, 1]], "z": 0}])",
       "set[0].positions[0]: expected [x, y]"},
      {disc, R"([{"type": "basin", "surface": "lake"}])", "set[0].surface: no surface 'lake'"},
      {strip, R"([{"type": "basin", "surface": "r"}])",
       "set[0].surface: a basin needs a rectangle, disc or ring"},
      {disc, R"([{"type": "basin", "surface": "pond", "thickness": 0.01}])",
       "set[0].thickness: must exceed inset"},
      {disc, R"([{"type": "basin", "surface": "pond", "heigth": 1}])",
       "set[0].heigth: unknown key"},
      {disc, R"([{"type": "terrain", "surface": "pond", "resolution": 5000}])",
       "set[0].resolution: gives"},
  };
  for (const auto& c : cases) {
    const Scene s = scene_with(d, c.surfaces, c.set);
    try {
      make_set_pieces(s);
      ADD_FAILURE() << "no error for " << c.set;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace wc
