// The set pieces' parts (author/set_pieces.h): a surface's footprint as the pieces see it,
// value noise, and one builder per kind (set_basin.cpp, set_terrain.cpp).
#pragma once
#include <string>
#include <vector>

#include "author/set_pieces.h"
#include "author/shape.h"

namespace wc {

class JsonView;
struct SurfaceSettings;

// A water surface's footprint in the world's xy plane and its rest level.
struct Footprint {
  BaseKind kind = BaseKind::Rectangle;
  double rest = 0;  // the lowest point of the placed base at rest (the body's rest level)
  // Rectangle, disc, ring: the centre, the yaw (radians about +z), half sizes / radii (world).
  double cx = 0, cy = 0, yaw = 0;
  double hx = 0.5, hy = 0.5;
  double r_in = 0, r_out = 1;
  // Strip: the centre line (world, z the base's rest height there) and half its width.
  std::vector<Vec3d> line;
  double half_width = 0.5;
  // The signed distance (world units, in xy) from (x, y) to the footprint's edge, negative
  // inside; `rest_here` (optional): the rest level that applies at (x, y) (a strip's local
  // height at its nearest centre point, else `rest`).
  double signed_distance(double x, double y, double* rest_here = nullptr) const;
  // The bounding box in xy: {x0, y0, x1, y1}.
  std::array<double, 4> bounds() const;
  // Rectangle and disc: the edge pushed out by `offset` (negative: inward), counter-clockwise
  // seen from above, `segments` points on a disc (4 on a rectangle).
  std::vector<std::array<double, 2>> outline(double offset, int segments) const;
};

// The footprint of surface `s` of the scene (`what` names it in errors).
Footprint surface_footprint(const SurfaceSettings& s, const std::string& what);

// Smooth value noise in [0, 1], octaves of halving amplitude (fBm), deterministic in seed.
double fbm(double x, double y, int octaves, unsigned seed);

// Per kind: the piece from its entry `v` (keys read and checked here) round `fp`.
SetPieceMesh make_set_basin(const JsonView& v, const Footprint& fp, const std::string& name);
SetPieceMesh make_set_trough(const JsonView& v, const Footprint& fp, const std::string& name);
SetPieceMesh make_set_pillar(const JsonView& v, const Footprint* fp, const std::string& name);
// fp: the surface whose edge the rocks follow or whose rest level is their waterline (or none).
SetPieceMesh make_set_rocks(const JsonView& v, const Footprint* fp, const std::string& name);
// insets[i]: how far inside footprint i its bank top stands (negative: outside).
SetPieceMesh make_set_terrain(const JsonView& v, const std::vector<Footprint>& fps,
                              const std::vector<double>& insets, const std::string& name);

// Shared: area-weighted vertex normals of an indexed mesh.
void set_vertex_normals(SetPieceMesh& m);
// A colour entry [r, g, b] in 0..1 (key `key` of v), or `fallback` when absent.
Vec3f set_colour(const JsonView& v, const char* key, Vec3f fallback);
// A number entry in [lo, hi] (key `key` of v), or `def` when absent.
double set_number(const JsonView& v, const char* key, double def, double lo, double hi);
// The texture noise's `seed` in [0, 2^30] (default 1).
unsigned set_seed(const JsonView& v);

}  // namespace wc
