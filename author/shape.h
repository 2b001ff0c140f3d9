// Shaping water surfaces (thesis Section 4.6, eq. 4.20): the patch's W×H grid is carried by a
// base surface, and the heights displace each grid point along the base surface's normal.
// Bases: a rectangle, a curved strip along a polyline or Catmull–Rom spline (a river bend), a
// disc and a ring (grid x → θ, y → r: each row is one ring of vertices, so a disc and a ring
// around it blend along r as rows, Figure 4.12). World axes: x east, y north, z up (Blender's
// convention); the image's x (columns) runs along +x and its y (rows, downward) along −y, so a
// patch seen from above looks like its video. docs/authoring.md gives every formula.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "author/base_field.h"
#include "core/field.h"
#include "core/mesh.h"
#include "core/patch.h"
#include "core/vecmath.h"

namespace wc {

// Where a surface or object sits in the world: p_world = position + R (scale p_local).
struct Placement {
  Vec3d position{0, 0, 0};
  Vec3d rotation_deg{0, 0, 0};
  double scale = 1.0;
  Mat3 rotation() const { return euler_xyz_degrees(rotation_deg); }
};

enum class BaseKind { Rectangle, Strip, Disc, Ring };
enum class CurveKind { Polyline, CatmullRom };

struct BaseSpec {
  BaseKind kind = BaseKind::Rectangle;
  // Rectangle: its size in world units along x (the grid's columns) and y (rows).
  double size_x = 1.0, size_y = 1.0;
  // Strip: the centre line (world points, z optional = 0), how it is drawn, its width. The
  // grid's x runs along the line by arc length, y across it (row 0 on the left of the travel
  // direction seen from above).
  std::vector<Vec3d> path;
  CurveKind curve = CurveKind::CatmullRom;
  double width = 1.0;
  // Disc (inner_radius 0) and ring: row 0 at inner_radius, the last row at outer_radius;
  // column i at angle θ_i = 2π i / W (counter-clockwise in the image, so clockwise seen from
  // above: the disc looks like the patch it was cut from). Optional profile: z as a piecewise
  // linear function of the radius fraction (r - inner)/(outer - inner), pairs (fraction, z)
  // with increasing fractions ("curved along r", the fountain of Figure 4.16).
  double inner_radius = 0.0, outer_radius = 1.0;
  std::vector<std::array<double, 2>> profile;
};

// The base surface sampled at the grid's points, computed once per scene (local coordinates,
// before placement). du, dv: the world displacement that one unit of the velocity component u,
// v (pixels) stands for: for the rectangle and strip the grid's tangents ∂P/∂x, ∂P/∂y (one
// pixel = one grid step); for the disc and ring the unit tangential and radial directions
// times the radial spacing (velocities there are tangential/radial in pixels, see
// circular_resample.h).
struct BaseGrid {
  BaseKind kind = BaseKind::Rectangle;
  int width = 0, height = 0;
  bool wrap_x = false;      // column W-1 is joined to column 0 (disc, ring)
  bool centre_row = false;  // row 0 is one point (disc)
  // +1 when the quad (i,j),(i,j+1),(i+1,j+1),(i+1,j) is counter-clockwise seen from the normal
  // side (rectangle, strip), -1 when it is the other way round (disc, ring).
  int orientation = 1;
  double radius0_rows = 0.0;  // disc, ring: the radius of row 0 in rows
  // Per grid point (base_field.h): stored for the strip, disc and ring, separable (a column's
  // part plus a row's, W + H values) for the rectangle.
  BaseField point, normal, du, dv;
  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
};

// Throws Error (naming `what`, e.g. "scene.json: surface.base") when the base cannot carry a
// W×H grid: W, H < 2, a non-positive size, fewer than two path points, a strip that folds over
// itself on the inside of a bend, radii out of order, a profile that is not increasing.
BaseGrid make_base_grid(const BaseSpec& spec, int width, int height, const std::string& what);

// Per base (shape_plane.cpp, shape_strip.cpp, shape_disc.cpp).
BaseGrid make_rectangle_grid(const BaseSpec& spec, int width, int height, const std::string& what);
BaseGrid make_strip_grid(const BaseSpec& spec, int width, int height, const std::string& what);
BaseGrid make_polar_grid(const BaseSpec& spec, int width, int height, const std::string& what);

struct ShapeSettings {
  double height_scale = 1.0;  // world units per patch height unit
  double fps = 25.0;          // velocity: pixels per frame -> per second
  Placement placement;
};

// One frame on the base: world positions (base point + height_scale h normal, then placed),
// world velocities (fps (u du + v dv), rotated and scaled) and foam, per grid point.
struct ShapedGrid {
  int width = 0, height = 0;
  bool wrap_x = false;
  int orientation = 1;
  Vec3d up{0, 0, 1};  // the placed base's up (fallback normal)
  std::vector<Vec3f> position, velocity;
  std::vector<float> foam;
};

// The fields must be base.width × base.height. On a disc or ring (closed round in θ) each row
// of height and velocity gets the seam closure: the source need not repeat across its width
// (a band made by `extend`), so column W-1 may meet column 0 with a step that is not one of
// the water's own. The excess e of that step over the mean of its two neighbouring steps is
// taken out by a linear ramp over the m = max(1, W/8) columns either side of θ = 0,
// h'(x) = h(x) - e·w(x), w = ½(1 - x/m) after the seam, -½(1 - (W-1-x)/m) before it: the
// step across θ = 0 becomes the ordinary one, the ramp's slope is e/(2m), and a row that
// already closes (a disc cut by `circular`) is left as it is (e ≈ 0). Foam is not changed.
void shape_frame(const BaseGrid& base, const Field& height, const Field& u, const Field& v,
                 const Field& foam, const ShapeSettings& s, ShapedGrid& out);

// The seam closure's ramp width and weight at column x of a W-wide closed row, and the excess
// of a row's step across θ = 0 (shape_frame).
int seam_closure_columns(int width);
double seam_closure_weight(int x, int width);
double seam_excess(const float* row, int width);

// Eq. 4.20: the point of the shaped surface at grid position (x, y): bilinear interpolation of
// the four surrounding grid vertices (columns wrap on a disc or ring, otherwise x, y are
// clamped to the grid).
Vec3d map_to_surface(const ShapedGrid& g, double x, double y);
// The shaped surface's unit normal at (x, y), from the bilinear surface's tangents.
Vec3d surface_normal_at(const ShapedGrid& g, double x, double y);

}  // namespace wc
