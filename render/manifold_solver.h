// Specular manifold solving through one refraction (Hanika, Droske, Fascione 2015, "Manifold
// Next Event Estimation"; Zeltner, Georgiev, Jakob 2020, "Specular Manifold Sampling"; docs/
// rendering.md "Caustics"): the point p(g) on the water surface (render/manifold_surface.h)
// through which light from a sun direction or a point light refracts to a point x below it.
//
// The constraint is the generalised half-vector's: with w_x the unit vector from p to x (in
// the water, index eta) and w_l the one from p to the light (in the air), Snell's law says the
// tangential parts of eta w_x and w_l cancel, so h = eta w_x + w_l is parallel to the normal n.
// As two equations in g: C(g) = slope(h) - slope(n) = 0, slope(a) = (a.x / a.z, a.y / a.z)
// (the water's normals point up, h down; the normal's length cancels in its slope, so the
// unnormalised interpolated normal and its exact per-triangle derivative serve). Newton steps
// g <- g - beta J^-1 C with J = dC/dg, beta halved where a step leaves the surface or does not
// shrink |C| and doubled back towards 1 after a good step (SMS's step control).
#pragma once
#include "render/manifold_surface.h"

namespace wc {

struct ManifoldTarget {
  bool directional = true;
  Vec3d w;  // directional: unit direction towards the light (the sampled sun direction)
  Vec3d y;  // a point light's position
};

struct ManifoldSolverOptions {
  int max_iterations = 20;
  double tolerance = 1e-5;  // |C| (slope units: radians near the zenith) to stop at
  // After converging, full Newton steps while they shrink |C|, to 1e-12 (at most 4): needed
  // where two solves' solutions are compared (manifold_light.cpp's random part), since 1e-5 in
  // slope units can leave g uncertain by more than the 1e-3 that tells two solutions apart
  // where x is far from the surface in grid units (|J| small).
  bool polish = true;
};

struct ManifoldSolution {
  GridCoords g;
  ManifoldPoint at;
  int iterations = 0;
};

// The constraint at `m` for x below it: C (2 values) and, when J is not null, dC/dg (row-major
// 2x2). False where it is not defined (h or n horizontal).
bool manifold_constraint(const ManifoldPoint& m, const Vec3d& x, const ManifoldTarget& l,
                         double eta, double C[2], double* J);

// Newton from `seed`; true with the solution when |C| fell below the tolerance on the surface.
// `iterations` receives the steps taken either way.
bool solve_manifold(const ManifoldSurface& s, const Vec3d& x, const ManifoldTarget& l, double eta,
                    GridCoords seed, ManifoldSolution& out, int& iterations,
                    const ManifoldSolverOptions& o = {});

// The radius (world units, horizontal) about the seed ray's point on the surface within which
// every solution lies, for x at height xz below a surface between heights bottom and top whose
// normals tilt at most atan(max_slope), the seed ray at theta0 from the zenith: a normal
// tilted by alpha turns the refracted direction by under 1.2 alpha, so a solution's direction
// from x lies within 1.2 alpha_max of the seed ray's, below the top: (top - bottom) tan theta0
// + H (tan(theta0 + 1.2 alpha_max) - tan theta0) + 0.02 H, H = top - xz
// (Manifold.EverySolutionLiesInTheSeedDisc).
double seed_disc_radius(double top, double bottom, double xz, double theta0, double max_slope);

// Whether the solution is a refraction from the light down to x: the light above the
// triangle and x below it.
bool is_refraction(const ManifoldPoint& m, const Vec3d& x, const ManifoldTarget& l);

// Reflection off the surface's air side (light reflected onto a point x above the water):
// the same constraint with eta = 1 (the tangential parts of w_x and w_l cancel: h = w_x + w_l
// parallel to n), the same solver and geometry term. Whether a solution is such a reflection:
// the light and x both above the triangle, on the side of its normal.
bool is_reflection(const ManifoldPoint& m, const Vec3d& x, const ManifoldTarget& l);

// The seed disc's radius for a reflection (world units, horizontal, about the mirror ray's
// point on the surface), for x at height xz above a surface between heights bottom and top
// whose normals tilt at most atan(max_slope), the mirror ray at theta0 from the downward
// vertical: a normal tilted by alpha turns the reflected direction by at most 2 alpha, so a
// solution's direction from x lies within 2 alpha_max of the mirror ray's, above the bottom:
// (top - bottom) tan theta0 + D (tan(theta0 + 2 alpha_max) - tan theta0) + 0.02 D,
// D = xz - bottom (theta0 + 2 alpha_max capped at 1.45 rad: grazing light is cut there).
double reflection_disc_radius(double top, double bottom, double xz, double theta0,
                              double max_slope);

// The generalised geometry term of the chain x - p - light: how the light's end spreads over
// the area around x. For x moved in its tangent plane (unit e1, e2), p follows the solution
// (dg/de = -J^-1 dC/de, the implicit function theorem), and the term is |(dp/de1 x dp/de2) .
// w_l|: for a sun the beam's cross-section per area at x (through flat water cos theta, theta
// the sun's angle from the zenith), for a point light that over r^2: the solid angle at the
// light per area at x. The irradiance at x is then L_sun dw T G (sun, per
// sampled direction) or I T G (point), with T the Fresnel transmittance and the absorption
// along x - p.
double manifold_geometry(const ManifoldPoint& m, const Vec3d& x, const Vec3d& e1, const Vec3d& e2,
                         const ManifoldTarget& l, double eta);

}  // namespace wc
