// The water as an Embree grid (docs/rendering.md "Geometry"): where a surface's triangles are a
// W x H grid of quads (each quad two consecutive triangles sharing its diagonal, as
// author/subdivide.cpp and the level-0 grids write them: rectangles, strips, rings and the
// lake at any subdivision level; not a disc, whose zipped rings are no grid), the renderer
// hands Embree an RTC_GEOMETRY_TYPE_GRID over the same vertices instead of the triangle list.
// Embree then builds its BVH over 3x3-vertex subgrids with compressed leaves: measured on a
// 2M-triangle two-time-step frame, the build 0.1-0.18 s instead of 0.7-0.8 s, the geometry's
// memory 19 MB instead of 144 MB (and no build transient of ~150 MB), and incoherent rays
// ~1.4x faster (docs/rendering.md "Speed").
//
// Embree splits each grid quad (x, y)..(x+1, y+1) along the (x+1, y)-(x, y+1) diagonal. The
// grid is laid out (mirrored in x where needed) so that this is the mesh's own diagonal in as
// many quads as possible: on the rectangles, strips and rings author writes, at levels 0 and 1,
// in every quad (render/water_grid_test.cpp), so the rendered triangles are the written ones
// exactly; where a mesh's diagonals were mixed the other quads would be split the other way
// (matching_quads says how many match). Shading interpolates the mesh's vertex normals,
// (s, t), velocities and foam over the triangle Embree hit.
#pragma once
#include <embree3/rtcore.h>

#include <cstddef>
#include <vector>

#include "core/mesh.h"

namespace wc {

struct WaterGrid {
  int width = 0, height = 0;  // vertices in x and y
  bool mirrored = false;      // grid x = the mesh's x counted from the other side
  bool flip_ng = false;       // the grid winds against the mesh (Embree's Ng points down)
  // Grid vertex (x + y * width) -> mesh vertex; empty where that is y * width + x (or, mirrored,
  // y * width + width - 1 - x): the level-0 grids, written row by row.
  std::vector<unsigned> vertex;
  std::vector<RTCGrid> tiles;  // Embree's grid primitives (prim id = index)
  struct Origin {
    int x, y;
  };
  std::vector<Origin> origin;                 // each tile's first vertex in the grid
  std::size_t matching_quads = 0, quads = 0;  // quads split along the mesh's own diagonal

  unsigned mesh_vertex(int x, int y) const {
    if (!vertex.empty()) return vertex[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    return unsigned(std::size_t(y) * std::size_t(width) +
                    std::size_t(mirrored ? width - 1 - x : x));
  }
};

// The grid structure of m's triangles; false (g untouched) where they are not a grid.
// `tile` is the most vertices a tile has along x or y (>= 2; Embree allows 32767).
bool find_water_grid(const Mesh& m, WaterGrid& g, int tile = 256);

// The triangle Embree hit: its vertices a, b, c in Embree's vertex order (the grid's, or the
// mesh's own for triangles) and the barycentrics (u, v) with p = (1-u-v) a + u b + v c; `id`
// numbers the grid's triangles (2 a quad) for the styles that tell triangles apart
// (wireframe).
struct WaterTriangle {
  unsigned a, b, c;
  float u, v;
  unsigned id;
};
// From a hit on grid tile `prim` at Embree's grid coordinates (u, v), both in [0, 1] across the
// tile.
WaterTriangle grid_triangle(const WaterGrid& g, unsigned prim, float u, float v);

// What a water hit reads of its triangle's vertices, interleaved in Embree's vertex order
// (World::update copies it from the mesh each frame): the three vertices of a hit lie in one
// or two cache lines instead of in four arrays of the mesh, in its own order.
struct ShadeVertex {
  Vec3f n;   // the mesh's vertex normal
  Vec2f st;  // surface coordinates
  float foam;
};

// A water geometry's Embree user data (World's, read by the filters in shadow_filter.cpp):
// the frame's mesh and, where Embree has it as a grid, the grid's layout.
struct WaterSurface {
  const Mesh* mesh = nullptr;
  const WaterGrid* grid = nullptr;     // nullptr: Embree has the mesh's own triangles
  const ShadeVertex* shade = nullptr;  // per vertex, Embree's order
};

// The triangle of a hit on a water geometry (primitive `prim`, Embree's u, v).
inline WaterTriangle water_triangle(const WaterSurface& s, unsigned prim, float u, float v) {
  if (!s.grid) {
    const auto& t = s.mesh->triangles[prim];
    return {unsigned(t[0]), unsigned(t[1]), unsigned(t[2]), u, v, prim};
  }
  return grid_triangle(*s.grid, prim, u, v);
}

// The mesh's vertex of Embree's vertex e.
inline unsigned mesh_vertex(const WaterSurface& s, unsigned e) {
  if (!s.grid) return e;
  const unsigned w = unsigned(s.grid->width);
  return s.grid->mesh_vertex(int(e % w), int(e / w));
}

// Embree's geometric normal of a water hit, turned to the mesh's winding (a grid mirrored in x,
// or with x and y swapped, winds the other way).
inline Vec3f water_ng(const WaterSurface& s, const Vec3f& raw) {
  return s.grid && s.grid->flip_ng ? -raw : raw;
}

// The shading and geometric normals of water triangle t (water_triangle) from the geometric
// normal `ng_raw` in the mesh's winding (water_ng) (a camera hit's and a shadow ray's crossing
// alike: smooth normal from the vertex normals in `shade`, the geometric one where they disagree
// about the side).
void water_normals(const ShadeVertex* shade, const WaterTriangle& t, const Vec3f& ng_raw, Vec3f& n,
                   Vec3f& ng);

}  // namespace wc
