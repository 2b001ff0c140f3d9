// The closed water body (see water_body.h).
#include "export/water_body.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace wc {

namespace {

std::uint64_t edge_key(int a, int b) {
  return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
}

struct PosHash {
  std::size_t operator()(const Vec3f& p) const {
    std::uint32_t b[3];
    std::memcpy(b, &p, 12);
    return std::size_t(b[0] * 73856093u ^ b[1] * 19349663u ^ b[2] * 83492791u);
  }
};
struct PosEq {
  bool operator()(const Vec3f& a, const Vec3f& b) const {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
};

}  // namespace

WaterBody make_water_body(const Mesh& m, Vec3f up, float depth) {
  WaterBody b;
  const std::size_t n = m.vertex_count();
  // Weld vertices of identical position (the seam copies) so the body has no inner walls.
  std::vector<int> remap(n);
  std::unordered_map<Vec3f, int, PosHash, PosEq> seen;
  seen.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    auto [it, fresh] = seen.emplace(m.position[k], int(b.position.size()));
    if (fresh) {
      b.position.push_back(m.position[k]);
      b.source.push_back(int(k));
    }
    remap[k] = it->second;
  }
  const int nt = int(b.position.size());
  b.top_vertices = std::size_t(nt);
  for (const auto& t : m.triangles) {
    const std::array<int, 3> q{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (q[0] == q[1] || q[1] == q[2] || q[0] == q[2]) continue;
    b.triangles.push_back(q);
  }
  b.top_triangles = b.triangles.size();
  const Vec3f down = up * -depth;
  for (int k = 0; k < nt; ++k) {
    b.position.push_back(b.position[std::size_t(k)] + down);
    b.source.push_back(b.source[std::size_t(k)]);
  }
  for (std::size_t f = 0; f < b.top_triangles; ++f) {
    const auto t = b.triangles[f];
    b.triangles.push_back({t[0] + nt, t[2] + nt, t[1] + nt});
  }
  // Boundary edges: used by one surface triangle (both directions counted together), found
  // by sorting the edges' keys.
  std::vector<std::uint64_t> keys;
  keys.reserve(b.top_triangles * 3);
  for (std::size_t f = 0; f < b.top_triangles; ++f)
    for (int e = 0; e < 3; ++e)
      keys.push_back(edge_key(b.triangles[f][e], b.triangles[f][(e + 1) % 3]));
  std::sort(keys.begin(), keys.end());
  const auto single = [&](std::uint64_t k) {
    const auto r = std::equal_range(keys.begin(), keys.end(), k);
    return r.second - r.first == 1;
  };
  for (std::size_t f = 0; f < b.top_triangles; ++f)
    for (int e = 0; e < 3; ++e) {
      const int a = b.triangles[f][e], c = b.triangles[f][(e + 1) % 3];
      if (!single(edge_key(a, c))) continue;
      // The wall below edge a->c, facing outwards (the surface's winding continued down).
      b.triangles.push_back({c, a, a + nt});
      b.triangles.push_back({c, a + nt, c + nt});
    }
  return b;
}

double estimated_band_voxels(double area, double perimeter, double depth, double voxel) {
  return 6.0 * (2.0 * area + perimeter * depth) / (voxel * voxel);
}

}  // namespace wc
