// Newton's method on the refraction constraint (see manifold_solver.h).
#include "render/manifold_solver.h"

#include <algorithm>
#include <cmath>

namespace wc {

namespace {

// d slope(a) for a change da of a.
void slope_delta(const Vec3d& a, const Vec3d& da, double out[2]) {
  const double iz2 = 1.0 / (a.z * a.z);
  out[0] = (da.x * a.z - a.x * da.z) * iz2;
  out[1] = (da.y * a.z - a.y * da.z) * iz2;
}

// The change of the unit vector along d (length r) for a change dd of d.
Vec3d unit_delta(const Vec3d& w, double r, const Vec3d& dd) {
  return (dd - w * dot(w, dd)) * (1.0 / r);
}

struct Chain {
  Vec3d wx, wl, h;
  double rx = 0, rl = 0;
};

bool chain(const ManifoldPoint& m, const Vec3d& x, const ManifoldTarget& l, double eta, Chain& c) {
  const Vec3d dx = x - m.p;
  c.rx = length(dx);
  if (!(c.rx > 1e-12)) return false;
  c.wx = dx * (1.0 / c.rx);
  if (l.directional) {
    c.wl = l.w;
  } else {
    const Vec3d dl = l.y - m.p;
    c.rl = length(dl);
    if (!(c.rl > 1e-12)) return false;
    c.wl = dl * (1.0 / c.rl);
  }
  c.h = c.wx * eta + c.wl;
  return std::fabs(c.h.z) > 1e-9 && std::fabs(m.n.z) > 1e-9;
}

double norm2(const double C[2]) {
  return C[0] * C[0] + C[1] * C[1];
}

}  // namespace

bool manifold_constraint(const ManifoldPoint& m, const Vec3d& x, const ManifoldTarget& l,
                         double eta, double C[2], double* J);

namespace {

// Full Newton steps after convergence, while they shrink |C|, to |C| < 1e-12 (at most 4:
// quadratic convergence takes 1e-5 there in two). The tolerance is in slope units, and a
// slope error dC moves g by J^-1 dC: where x is far from the surface in grid units (a wall a
// metre from the water it sees, a deep bed on a fine grid) |J| is small and 1e-5 leaves g
// uncertain by more than the 1e-3 by which the random part tells two solutions apart
// (manifold_light.cpp): without it a wall 1-2 units from flat water got up to 1.9 times its
// reflected light, the one solution reached from two seeds counted as two.
void polish(const ManifoldSurface& s, const Vec3d& x, const ManifoldTarget& l, double eta,
            GridCoords& g, ManifoldPoint& m, double C[2], double J[4], int& iterations) {
  for (int k = 0; k < 4 && norm2(C) > 1e-24; ++k) {
    const double det = J[0] * J[3] - J[1] * J[2];
    if (!(std::fabs(det) > 1e-300)) return;
    const GridCoords n{g.x - (J[3] * C[0] - J[1] * C[1]) / det,
                       g.y - (-J[2] * C[0] + J[0] * C[1]) / det};
    ManifoldPoint mn;
    double Cn[2], Jn[4];
    if (!s.eval(n.x, n.y, mn) || !manifold_constraint(mn, x, l, eta, Cn, Jn) ||
        !(norm2(Cn) < norm2(C)))
      return;
    ++iterations;
    g = n, m = mn;
    C[0] = Cn[0], C[1] = Cn[1];
    for (int i = 0; i < 4; ++i) J[i] = Jn[i];
  }
}

}  // namespace

bool manifold_constraint(const ManifoldPoint& m, const Vec3d& x, const ManifoldTarget& l,
                         double eta, double C[2], double* J) {
  Chain c;
  if (!chain(m, x, l, eta, c)) return false;
  C[0] = c.h.x / c.h.z - m.n.x / m.n.z;
  C[1] = c.h.y / c.h.z - m.n.y / m.n.z;
  if (!J) return true;
  for (int k = 0; k < 2; ++k) {
    // p moves by dp[k]: w_x (towards x) and w_l (towards a point light) turn against it.
    Vec3d dh = unit_delta(c.wx, c.rx, -m.dp[k]) * eta;
    if (!l.directional) dh += unit_delta(c.wl, c.rl, -m.dp[k]);
    double sh[2], sn[2];
    slope_delta(c.h, dh, sh);
    slope_delta(m.n, m.dn[k], sn);
    J[0 * 2 + k] = sh[0] - sn[0];
    J[1 * 2 + k] = sh[1] - sn[1];
  }
  return true;
}

bool solve_manifold(const ManifoldSurface& s, const Vec3d& x, const ManifoldTarget& l, double eta,
                    GridCoords seed, ManifoldSolution& out, int& iterations,
                    const ManifoldSolverOptions& o) {
  iterations = 0;
  GridCoords g = seed;
  ManifoldPoint m;
  double C[2], J[4];
  if (!s.eval(g.x, g.y, m) || !manifold_constraint(m, x, l, eta, C, J)) return false;
  double beta = 1.0;
  const double tol2 = o.tolerance * o.tolerance;
  while (iterations < o.max_iterations) {
    if (norm2(C) < tol2) {
      if (o.polish) polish(s, x, l, eta, g, m, C, J, iterations);
      out.g = g;
      out.at = m;
      out.iterations = iterations;
      return true;
    }
    ++iterations;
    const double det = J[0] * J[3] - J[1] * J[2];
    if (!(std::fabs(det) > 1e-300)) return false;
    const double dx = (J[3] * C[0] - J[1] * C[1]) / det;
    const double dy = (-J[2] * C[0] + J[0] * C[1]) / det;
    // Step control: a step that leaves the surface or does not reduce |C| is halved.
    bool taken = false;
    while (beta > 1e-4) {
      const GridCoords n{g.x - beta * dx, g.y - beta * dy};
      ManifoldPoint mn;
      double Cn[2], Jn[4];
      if (s.eval(n.x, n.y, mn) && manifold_constraint(mn, x, l, eta, Cn, Jn) &&
          norm2(Cn) < norm2(C)) {
        g = n, m = mn;
        C[0] = Cn[0], C[1] = Cn[1];
        for (int i = 0; i < 4; ++i) J[i] = Jn[i];
        beta = std::min(1.0, 2.0 * beta);
        taken = true;
        break;
      }
      beta *= 0.5;
    }
    if (!taken) return false;
  }
  if (norm2(C) < tol2) {
    if (o.polish) polish(s, x, l, eta, g, m, C, J, iterations);
    out.g = g;
    out.at = m;
    out.iterations = iterations;
    return true;
  }
  return false;
}

double seed_disc_radius(double top, double bottom, double xz, double theta0, double max_slope) {
  const double H = std::max(0.0, top - xz);
  const double spread = std::min(theta0 + 1.2 * std::atan(max_slope), 1.4);
  const double t0 = std::tan(theta0);
  return (top - bottom) * t0 + H * (std::tan(spread) - t0) + 0.02 * H;
}

bool is_refraction(const ManifoldPoint& m, const Vec3d& x, const ManifoldTarget& l) {
  const Vec3d wl = l.directional ? l.w : l.y - m.p;
  return dot(wl, m.ng) > 0.0 && dot(x - m.p, m.ng) < 0.0 && dot(wl, m.n) > 0.0 &&
         dot(x - m.p, m.n) < 0.0;
}

bool is_reflection(const ManifoldPoint& m, const Vec3d& x, const ManifoldTarget& l) {
  const Vec3d wl = l.directional ? l.w : l.y - m.p;
  return dot(wl, m.ng) > 0.0 && dot(x - m.p, m.ng) > 0.0 && dot(wl, m.n) > 0.0 &&
         dot(x - m.p, m.n) > 0.0;
}

double reflection_disc_radius(double top, double bottom, double xz, double theta0,
                              double max_slope) {
  const double D = std::max(0.0, xz - bottom);
  const double spread = std::min(theta0 + 2.0 * std::atan(max_slope), 1.45);
  const double t0 = std::tan(std::min(theta0, 1.45));
  return (top - bottom) * t0 + D * (std::tan(spread) - t0) + 0.02 * D;
}

double manifold_geometry(const ManifoldPoint& m, const Vec3d& x, const Vec3d& e1, const Vec3d& e2,
                         const ManifoldTarget& l, double eta) {
  Chain c;
  double C[2], J[4];
  if (!chain(m, x, l, eta, c) || !manifold_constraint(m, x, l, eta, C, J)) return 0.0;
  const double det = J[0] * J[3] - J[1] * J[2];
  if (!(std::fabs(det) > 1e-300)) return 0.0;
  Vec3d dp[2];
  const Vec3d e[2] = {e1, e2};
  for (int k = 0; k < 2; ++k) {
    // x moves by e: only w_x depends on it directly.
    double dc[2];
    slope_delta(c.h, unit_delta(c.wx, c.rx, e[k]) * eta, dc);
    const double gx = -(J[3] * dc[0] - J[1] * dc[1]) / det;
    const double gy = -(-J[2] * dc[0] + J[0] * dc[1]) / det;
    dp[k] = m.dp[0] * gx + m.dp[1] * gy;
  }
  const double a = std::fabs(dot(cross(dp[0], dp[1]), c.wl));
  return l.directional ? a : a / (c.rl * c.rl);
}

}  // namespace wc
