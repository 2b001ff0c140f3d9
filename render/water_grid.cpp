// The water's grid structure (see water_grid.h): quads from consecutive triangle pairs, grid
// coordinates by a breadth-first walk over the quads from a corner, checked to be one full
// W x H grid.
#include "render/water_grid.h"

#include <algorithm>
#include <array>
#include <cstdint>

#include "render/hit.h"

namespace wc {

namespace {

using Quad = std::array<unsigned, 4>;  // counter-clockwise

// Triangles A = (p, q, r) and B = (q, p, s) sharing the edge p-q make the quad (p, s, q, r):
// its diagonal joins corners 0 and 2. False when A and B share no edge the opposite way round.
bool quad_of(const std::array<int, 3>& A, const std::array<int, 3>& B, Quad& q) {
  for (int i = 0; i < 3; ++i) {
    const int p = A[i], qv = A[(i + 1) % 3], r = A[(i + 2) % 3];
    for (int j = 0; j < 3; ++j) {
      if (B[j] != qv || B[(j + 1) % 3] != p) continue;
      const int s = B[(j + 2) % 3];
      if (s == p || s == qv || s == r || r == p || r == qv) return false;
      q = {unsigned(p), unsigned(s), unsigned(qv), unsigned(r)};
      return true;
    }
  }
  return false;
}

struct Coord {
  int x = -1, y = -1;
};

// Vertex -> the quads it is a corner of (CSR).
struct VertexQuads {
  std::vector<unsigned> offset, quad;
  VertexQuads(const std::vector<Quad>& quads, std::size_t nv) : offset(nv + 1, 0) {
    for (const Quad& q : quads)
      for (unsigned v : q) ++offset[v + 1];
    for (std::size_t v = 0; v < nv; ++v) offset[v + 1] += offset[v];
    quad.resize(offset[nv]);
    std::vector<unsigned> fill(offset.begin(), offset.end() - 1);
    for (std::size_t k = 0; k < quads.size(); ++k)
      for (unsigned v : quads[k]) quad[fill[v]++] = unsigned(k);
  }
  std::size_t count(unsigned v) const { return offset[v + 1] - offset[v]; }
};

// Gives the corners of quad q (after the one at `from`) grid coordinates from its edge
// cyc[m] -> cyc[m+1], already placed: counter-clockwise, the next two corners lie a quarter
// turn (+90 degrees) from that edge's direction. False on a conflict (no grid).
bool place(const Quad& cyc, int m, std::vector<Coord>& c) {
  const Coord a = c[cyc[std::size_t(m)]], b = c[cyc[std::size_t((m + 1) % 4)]];
  const int dx = b.x - a.x, dy = b.y - a.y;
  if (std::abs(dx) + std::abs(dy) != 1) return false;
  const Coord want[2] = {{b.x - dy, b.y + dx}, {a.x - dy, a.y + dx}};
  for (int k = 0; k < 2; ++k) {
    Coord& w = c[cyc[std::size_t((m + 2 + k) % 4)]];
    if (w.x < 0) {
      if (want[k].x < 0 || want[k].y < 0) return false;
      w = want[k];
    } else if (w.x != want[k].x || w.y != want[k].y) {
      return false;
    }
  }
  return true;
}

// The breadth-first walk: every quad reached across a shared edge, its corners placed.
bool walk(const std::vector<Quad>& quads, const VertexQuads& vq, std::vector<Coord>& c) {
  // Start at a corner: a vertex of exactly one quad, that quad's first corner (0, 0).
  unsigned start = ~0u;
  for (unsigned v = 0; v + 1 < vq.offset.size() && start == ~0u; ++v)
    if (vq.count(v) == 1) start = v;
  if (start == ~0u) return false;
  const unsigned q0 = vq.quad[vq.offset[start]];
  int k0 = 0;
  while (quads[q0][std::size_t(k0)] != start) ++k0;
  c[start] = {0, 0};
  c[quads[q0][std::size_t((k0 + 1) % 4)]] = {1, 0};
  if (!place(quads[q0], k0, c)) return false;
  std::vector<std::uint8_t> seen(quads.size(), 0);
  std::vector<unsigned> queue{q0};
  seen[q0] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Quad& q = quads[queue[head]];
    for (int k = 0; k < 4; ++k) {
      const unsigned a = q[std::size_t(k)], b = q[std::size_t((k + 1) % 4)];
      for (unsigned i = vq.offset[a]; i < vq.offset[a + 1]; ++i) {
        const unsigned n = vq.quad[i];
        if (seen[n]) continue;
        const Quad& nq = quads[n];
        int m = -1;  // the neighbour runs the shared edge b -> a
        for (int j = 0; j < 4; ++j)
          if (nq[std::size_t(j)] == b && nq[std::size_t((j + 1) % 4)] == a) m = j;
        if (m < 0) continue;
        if (!place(nq, m, c)) return false;
        seen[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return queue.size() == quads.size();
}

void make_tiles(WaterGrid& g, int tile) {
  const int step = std::max(1, tile - 1);  // tiles share their border vertices
  for (int y0 = 0; y0 + 1 < g.height; y0 += step)
    for (int x0 = 0; x0 + 1 < g.width; x0 += step) {
      RTCGrid t;
      t.startVertexID = unsigned(std::size_t(y0) * std::size_t(g.width) + std::size_t(x0));
      t.stride = unsigned(g.width);
      t.width = static_cast<unsigned short>(std::min(tile, g.width - x0));
      t.height = static_cast<unsigned short>(std::min(tile, g.height - y0));
      g.tiles.push_back(t);
      g.origin.push_back({x0, y0});
    }
}

}  // namespace

bool find_water_grid(const Mesh& m, WaterGrid& out, int tile) {
  const std::size_t nt = m.triangles.size(), nv = m.vertex_count();
  if (nt < 2 || nt % 2 != 0 || nv < 4 || tile < 2 || tile > 32767) return false;
  std::vector<Quad> quads(nt / 2);
  for (std::size_t f = 0; f < quads.size(); ++f)
    if (!quad_of(m.triangles[2 * f], m.triangles[2 * f + 1], quads[f])) return false;
  std::vector<Coord> c(nv);
  {
    const VertexQuads vq(quads, nv);
    if (!walk(quads, vq, c)) return false;
  }
  WaterGrid g;
  for (const Coord& p : c) {
    if (p.x < 0) return false;  // a vertex of no quad
    g.width = std::max(g.width, p.x + 1);
    g.height = std::max(g.height, p.y + 1);
  }
  if (std::size_t(g.width) * std::size_t(g.height) != nv ||
      std::size_t(g.width - 1) * std::size_t(g.height - 1) != quads.size())
    return false;
  // A mesh written row by row whose walk ran down its columns: swap x and y, so that the
  // grid's rows are the mesh's and no vertex table is needed (the winding turns over).
  bool by_columns = true;
  for (std::size_t v = 0; v < nv && by_columns; ++v)
    by_columns = std::size_t(c[v].x) * std::size_t(g.height) + std::size_t(c[v].y) == v;
  if (by_columns) {
    for (Coord& p : c) std::swap(p.x, p.y);
    std::swap(g.width, g.height);
  }
  // Embree's diagonal runs (x+1, y)-(x, y+1); the mesh's joins quad corners 0 and 2.
  std::size_t anti = 0;
  for (const Quad& q : quads) {
    const Coord a = c[q[0]], b = c[q[2]];
    if ((a.x - b.x) * (a.y - b.y) < 0) ++anti;
  }
  g.quads = quads.size();
  g.mirrored = 2 * anti < quads.size();
  g.matching_quads = g.mirrored ? quads.size() - anti : anti;
  g.flip_ng = g.mirrored != by_columns;
  std::vector<unsigned> vertex(nv, ~0u);
  bool row_major = true;
  for (std::size_t v = 0; v < nv; ++v) {
    const int x = g.mirrored ? g.width - 1 - c[v].x : c[v].x;
    const std::size_t at = std::size_t(c[v].y) * std::size_t(g.width) + std::size_t(x);
    if (vertex[at] != ~0u) return false;
    vertex[at] = unsigned(v);
    row_major = row_major && std::size_t(c[v].y) * std::size_t(g.width) + std::size_t(c[v].x) == v;
  }
  if (!row_major) g.vertex = std::move(vertex);
  make_tiles(g, tile);
  out = std::move(g);
  return true;
}

WaterTriangle grid_triangle(const WaterGrid& g, unsigned prim, float u, float v) {
  const RTCGrid& t = g.tiles[prim];
  const WaterGrid::Origin o = g.origin[prim];
  const float X = u * float(t.width - 1), Y = v * float(t.height - 1);
  const int xi = std::clamp(int(X), 0, int(t.width) - 2);
  const int yi = std::clamp(int(Y), 0, int(t.height) - 2);
  const float fu = std::clamp(X - float(xi), 0.f, 1.f), fv = std::clamp(Y - float(yi), 0.f, 1.f);
  const int x = o.x + xi, y = o.y + yi;
  const unsigned quad = unsigned(std::size_t(y) * std::size_t(g.width - 1) + std::size_t(x));
  const unsigned v00 = unsigned(std::size_t(y) * std::size_t(g.width) + std::size_t(x));
  const unsigned v01 = v00 + unsigned(g.width);
  if (fu + fv <= 1.f) return {v00, v00 + 1, v01, fu, fv, 2 * quad};
  return {v01 + 1, v01, v00 + 1, 1.f - fu, 1.f - fv, 2 * quad + 1};
}

void water_normals(const ShadeVertex* shade, const WaterTriangle& t, const Vec3f& ng_raw, Vec3f& n,
                   Vec3f& ng) {
  const Vec3f& a = shade[t.a].n;
  const Vec3f& b = shade[t.b].n;
  const Vec3f& c = shade[t.c].n;
  // Embree's geometric normal, (p1 - p0) x (p2 - p0) of the triangle at the ray's time:
  // counter-clockwise seen from above the water. (The positions are not read: on a mesh of
  // millions of triangles every vertex array read is a cache miss.)
  ng = normalize(ng_raw, Vec3f{0, 0, 1});
  n = normalize(bary(a, b, c, t.u, t.v), ng);
  if (dot(n, ng) <= 0.f) n = ng;
}

}  // namespace wc
