// The curved strip base (thesis Section 4.6, Figure 4.11: a river bend): a centre line through
// the user's points, drawn as a polyline or a uniform Catmull–Rom spline, and a width. Grid
// column i lies at arc length i/(W-1)·L along the line, row j at offset (j/(H-1) - 1/2)·width
// along the horizontal across-vector A = T × z (row 0 on the left of the travel direction);
// the normal is A × T (up for a level line, tilted for a slide that descends).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "author/shape.h"
#include "core/error.h"

namespace wc {

namespace {

Vec3d catmull_rom(const Vec3d& p0, const Vec3d& p1, const Vec3d& p2, const Vec3d& p3, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (p1 * 2.0 + (p2 - p0) * t + (p0 * 2.0 - p1 * 5.0 + p2 * 4.0 - p3) * t2 +
          (p1 * 3.0 - p0 - p2 * 3.0 + p3) * t3) *
         0.5;
}

// The phantom point beyond an end of the spline: quadratic extrapolation through the last
// three points (keeps the end's curvature), linear with two.
Vec3d before_first(const Vec3d& a, const Vec3d& b, const Vec3d* c) {
  return c ? a * 3.0 - b * 3.0 + *c : a * 2.0 - b;
}

// The centre line as a dense polyline (64 samples per spline segment, the points themselves
// for a polyline).
std::vector<Vec3d> dense_line(const BaseSpec& spec) {
  const std::vector<Vec3d>& p = spec.path;
  if (spec.curve == CurveKind::Polyline) return p;
  std::vector<Vec3d> out;
  const int n = int(p.size());
  const int steps = 64;
  for (int k = 0; k + 1 < n; ++k) {
    const Vec3d p0 = k > 0 ? p[k - 1] : before_first(p[0], p[1], n > 2 ? &p[2] : nullptr);
    const Vec3d p3 =
        k + 2 < n ? p[k + 2] : before_first(p[n - 1], p[n - 2], n > 2 ? &p[n - 3] : nullptr);
    for (int s = 0; s < steps; ++s)
      out.push_back(catmull_rom(p0, p[k], p[k + 1], p3, double(s) / steps));
  }
  out.push_back(p.back());
  return out;
}

// Arc-length parametrised polyline.
struct ArcLine {
  std::vector<Vec3d> pts;
  std::vector<double> len;  // cumulative
  double total() const { return len.back(); }
  Vec3d at(double s) const {
    s = std::clamp(s, 0.0, total());
    const auto it = std::upper_bound(len.begin(), len.end(), s);
    std::size_t k = std::size_t(std::max<std::ptrdiff_t>(1, it - len.begin())) - 1;
    k = std::min(k, pts.size() - 2);
    const double seg = len[k + 1] - len[k];
    const double f = seg > 0 ? (s - len[k]) / seg : 0.0;
    return pts[k] * (1 - f) + pts[k + 1] * f;
  }
};

ArcLine arc_line(std::vector<Vec3d> pts) {
  ArcLine a;
  a.len.push_back(0);
  a.pts.push_back(pts[0]);
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double d = length(pts[k] - a.pts.back());
    if (d <= 1e-12) continue;  // repeated points
    a.pts.push_back(pts[k]);
    a.len.push_back(a.len.back() + d);
  }
  return a;
}

}  // namespace

BaseGrid make_strip_grid(const BaseSpec& spec, int width, int height, const std::string& what) {
  if (spec.path.size() < 2) throw Error(what + ".path: expected at least two points");
  if (!(spec.width > 0) || !std::isfinite(spec.width))
    throw Error(what + ".width: expected a positive number");
  const ArcLine line = arc_line(dense_line(spec));
  if (line.pts.size() < 2 || line.total() <= 0)
    throw Error(what + ".path: the points do not make a line of positive length");
  const double L = line.total();
  // A polyline turns its corners over one strip width so the inner edge does not fold; a
  // spline is already smooth.
  const double window = spec.curve == CurveKind::Polyline ? spec.width : L * 1e-4;

  BaseGrid g;
  g.kind = BaseKind::Strip;
  g.width = width;
  g.height = height;
  g.orientation = 1;
  const std::size_t n = std::size_t(width) * height;
  g.point.resize(n);
  g.normal.resize(n);
  g.du.resize(n);
  g.dv.resize(n);
  Vec3d prev_across{0, -1, 0};
  for (int i = 0; i < width; ++i) {
    const double s = L * i / (width - 1);
    const Vec3d c = line.at(s);
    const Vec3d t = normalize(line.at(s + 0.5 * window) - line.at(s - 0.5 * window), {1, 0, 0});
    Vec3d a = cross(t, Vec3d{0, 0, 1});
    if (length(a) < 1e-3)  // a vertical stretch (a fall): keep the previous across-vector
      a = prev_across - t * dot(prev_across, t);
    a = normalize(a, prev_across);
    prev_across = a;
    const Vec3d nrm = normalize(cross(a, t));
    for (int j = 0; j < height; ++j) {
      const std::size_t k = g.index(i, j);
      g.point[k] = c + a * ((double(j) / (height - 1) - 0.5) * spec.width);
      g.normal[k] = nrm;
    }
  }
  // Tangents per grid step (velocity frame) by differences; a fold shows as a reversed frame.
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const int ia = std::max(0, i - 1), ib = std::min(width - 1, i + 1);
      const int ja = std::max(0, j - 1), jb = std::min(height - 1, j + 1);
      const std::size_t k = g.index(i, j);
      g.du[k] = (g.point[g.index(ib, j)] - g.point[g.index(ia, j)]) / double(ib - ia);
      g.dv[k] = (g.point[g.index(i, jb)] - g.point[g.index(i, ja)]) / double(jb - ja);
      if (dot(cross(g.dv[k], g.du[k]), g.normal[k]) <= 0) {
        std::ostringstream m;
        m << std::setprecision(4) << what << ".width: a strip " << spec.width
          << " wide folds over itself on the inside of a bend (at " << L * i / (width - 1) << " of "
          << L << " along the path); use a narrower strip or a wider bend";
        throw Error(m.str());
      }
    }
  return g;
}

}  // namespace wc
