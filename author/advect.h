// Advecting objects through a water patch's velocity field (thesis Section 4.4, eqs.
// 4.11–4.19): the velocity at the object's grid position (x, y) is the bilinear
// interpolation of the four nearest grid points (eqs. 4.11–4.17, Field::sample), an optional
// global flow vector is added, the object moves x' = x + u, y' = y + v (eqs. 4.18–4.19), and a
// position outside the grid is moved to the nearest boundary position.
// On a disc or ring (velocities tangential/radial, see circular_resample.h) the same step is
// taken in the plane around the centre, in row units: c' = c + v r̂ + u θ̂, then back to
// (column, row); columns wrap round, rows are clamped. Positions are mapped onto the shaped
// surface with eq. 4.20 (shape.h map_to_surface).
#pragma once
#include "author/shape.h"
#include "core/field.h"

namespace wc {

// How the grid's velocities move a point: the grid's size and, for a disc or ring, the polar
// layout (from the base: BaseGrid::wrap_x, radius0_rows).
struct GridMotion {
  int width = 0, height = 0;
  bool polar = false;
  double radius0_rows = 0;  // radius of row 0, in rows
};
GridMotion grid_motion_of(const BaseGrid& base);
GridMotion plane_motion(int width, int height);

// Eqs. 4.11–4.17 plus the global flow: (u, v) at (x, y). Columns wrap on a polar grid.
Vec2d velocity_at(const GridMotion& g, const Field& u, const Field& v, Vec2d p, Vec2d global_flow);

// One frame: eqs. 4.18–4.19 and the clamp to the grid (see above for polar grids).
Vec2d advect_step(const GridMotion& g, const Field& u, const Field& v, Vec2d p, Vec2d global_flow);

// The point clamped into the grid (columns wrapped on a polar grid).
Vec2d clamp_to_grid(const GridMotion& g, Vec2d p);

}  // namespace wc
