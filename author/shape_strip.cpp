// The curved strip base (thesis Section 4.6, Figure 4.11: a river bend, a slide): a centre line
// through the user's points, drawn as a polyline or a uniform Catmull–Rom spline, and a width.
// Grid column i lies at arc length i/(W-1)·L along the line (the spline's arc length
// integrated from its analytic derivative and inverted by Newton's method), row j at offset
// (j/(H-1) - 1/2)·width along the across-vector A. The tangent T is the spline's analytic
// derivative; A starts horizontal, A = T × z (row 0 on the left of the travel direction), and
// is carried along the line by the rotation-minimising frame of the double reflection method
// (Wang, Jüttler, Zheng, Liu 2008), so it never twists about the line; the normal is A × T (up
// for a level line, tilted for a slide that descends).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "author/shape.h"
#include "core/error.h"

namespace wc {

namespace {

// The phantom point beyond an end of the spline: quadratic extrapolation through the last
// three points (keeps the end's curvature), linear with two.
Vec3d beyond(const Vec3d& a, const Vec3d& b, const Vec3d* c) {
  return c ? a * 3.0 - b * 3.0 + *c : a * 2.0 - b;
}

// The centre line as a function of a parameter u in [0, segments]: position and derivative.
class CentreLine {
 public:
  explicit CentreLine(const BaseSpec& spec) : spline_(spec.curve == CurveKind::CatmullRom) {
    for (const Vec3d& p : spec.path)  // repeated points make no segment
      if (pts_.empty() || length(p - pts_.back()) > 1e-12) pts_.push_back(p);
  }
  int segments() const { return int(pts_.size()) - 1; }

  void eval(double u, Vec3d& pos, Vec3d& deriv) const {
    const int n = segments();
    const int k = std::clamp(int(std::floor(u)), 0, n - 1);
    const double t = u - k;
    const Vec3d &p1 = pts_[k], &p2 = pts_[k + 1];
    if (!spline_) {
      pos = p1 + (p2 - p1) * t;
      deriv = p2 - p1;
      return;
    }
    const int m = int(pts_.size());
    const Vec3d p0 = k > 0 ? pts_[k - 1] : beyond(pts_[0], pts_[1], m > 2 ? &pts_[2] : nullptr);
    const Vec3d p3 =
        k + 2 < m ? pts_[k + 2] : beyond(pts_[m - 1], pts_[m - 2], m > 2 ? &pts_[m - 3] : nullptr);
    // Uniform Catmull–Rom: C(t) = ½ (2p1 + (p2-p0) t + (2p0-5p1+4p2-p3) t² + (-p0+3p1-3p2+p3) t³).
    const Vec3d b = p2 - p0, c = p0 * 2.0 - p1 * 5.0 + p2 * 4.0 - p3,
                d = p1 * 3.0 - p0 - p2 * 3.0 + p3;
    pos = (p1 * 2.0 + b * t + c * (t * t) + d * (t * t * t)) * 0.5;
    deriv = (b + c * (2 * t) + d * (3 * t * t)) * 0.5;
  }
  double speed(double u) const {
    Vec3d p, d;
    eval(u, p, d);
    return length(d);
  }
  // ∫_a^b |C'(u)| du by 5-point Gauss–Legendre (a and b within one segment).
  double arc(double a, double b) const {
    static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                0.9061798459386640};
    static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                0.2369268850561891, 0.2369268850561891};
    const double h = 0.5 * (b - a), m = 0.5 * (a + b);
    double s = 0;
    for (int k = 0; k < 5; ++k) s += w[k] * speed(m + h * x[k]);
    return s * h;
  }

 private:
  bool spline_;
  std::vector<Vec3d> pts_;
};

// Arc length of the centre line: a table at kSub sub-intervals per segment, inverted by
// Newton's method inside the sub-interval.
class ArcLength {
 public:
  static constexpr int kSub = 64;
  explicit ArcLength(const CentreLine& c) : c_(c) {
    const int n = c.segments() * kSub;
    s_.assign(std::size_t(n) + 1, 0.0);
    for (int k = 0; k < n; ++k) s_[k + 1] = s_[k] + c.arc(double(k) / kSub, double(k + 1) / kSub);
  }
  double total() const { return s_.back(); }
  // The parameter at arc length s.
  double param(double s) const {
    s = std::clamp(s, 0.0, total());
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    const int k = std::clamp(int(it - s_.begin()) - 1, 0, int(s_.size()) - 2);
    const double u0 = double(k) / kSub, u1 = double(k + 1) / kSub;
    const double seg = s_[k + 1] - s_[k];
    double u = seg > 0 ? u0 + (u1 - u0) * (s - s_[k]) / seg : u0;
    for (int it2 = 0; it2 < 8; ++it2) {
      const double f = s_[k] + c_.arc(u0, u) - s;
      const double v = c_.speed(u);
      if (v <= 1e-300) break;
      const double du = f / v;
      u = std::clamp(u - du, u0, u1);
      if (std::abs(du) < 1e-14) break;
    }
    return u;
  }

 private:
  const CentreLine& c_;
  std::vector<double> s_;
};

// One double-reflection step of the rotation-minimising frame: the across-vector r at x0 with
// tangent t0 carried to x1 with tangent t1.
Vec3d reflect_frame(const Vec3d& x0, const Vec3d& t0, const Vec3d& r0, const Vec3d& x1,
                    const Vec3d& t1) {
  const Vec3d v1 = x1 - x0;
  const double c1 = dot(v1, v1);
  if (c1 <= 1e-300) return r0;
  const Vec3d rl = r0 - v1 * (2.0 / c1 * dot(v1, r0));
  const Vec3d tl = t0 - v1 * (2.0 / c1 * dot(v1, t0));
  const Vec3d v2 = t1 - tl;
  const double c2 = dot(v2, v2);
  const Vec3d r1 = c2 <= 1e-300 ? rl : rl - v2 * (2.0 / c2 * dot(v2, rl));
  return normalize(r1 - t1 * dot(r1, t1), rl);  // re-orthogonalised against rounding
}

// The first across-vector: horizontal, on the right of the travel direction (T × z), or, for
// a line that starts vertically, -y turned into the normal plane.
Vec3d first_across(const Vec3d& t) {
  Vec3d a = cross(t, Vec3d{0, 0, 1});
  if (length(a) < 1e-6) a = Vec3d{0, -1, 0} - t * dot(Vec3d{0, -1, 0}, t);
  return normalize(a, {0, -1, 0});
}

}  // namespace

BaseGrid make_strip_grid(const BaseSpec& spec, int width, int height, const std::string& what) {
  if (spec.path.size() < 2) throw Error(what + ".path: expected at least two points");
  if (!(spec.width > 0) || !std::isfinite(spec.width))
    throw Error(what + ".width: expected a positive number");
  const CentreLine line(spec);
  if (line.segments() < 1)
    throw Error(what + ".path: the points do not make a line of positive length");
  const ArcLength arc(line);
  const double L = arc.total();
  if (!(L > 0) || !std::isfinite(L))
    throw Error(what + ".path: the points do not make a line of positive length");

  // Centre and unit tangent per column. A polyline turns its corners over one strip width (the
  // tangent is the chord over that window), so the inner edge does not fold.
  std::vector<Vec3d> centre(width), tangent(width);
  const bool poly = spec.curve == CurveKind::Polyline;
  for (int i = 0; i < width; ++i) {
    const double s = L * i / (width - 1);
    Vec3d d;
    line.eval(arc.param(s), centre[i], d);
    if (poly) {
      Vec3d pa, pb, dd;
      line.eval(arc.param(s - 0.5 * spec.width), pa, dd);
      line.eval(arc.param(s + 0.5 * spec.width), pb, dd);
      d = pb - pa;
    }
    tangent[i] = normalize(d, i > 0 ? tangent[i - 1] : Vec3d{1, 0, 0});
  }

  BaseGrid g;
  g.kind = BaseKind::Strip;
  g.width = width;
  g.height = height;
  g.orientation = 1;
  const std::size_t n = std::size_t(width) * height;
  std::vector<Vec3d> point(n), normal(n), du(n), dv(n);
  Vec3d a = first_across(tangent[0]);
  for (int i = 0; i < width; ++i) {
    if (i > 0) a = reflect_frame(centre[i - 1], tangent[i - 1], a, centre[i], tangent[i]);
    const Vec3d nrm = normalize(cross(a, tangent[i]));
    for (int j = 0; j < height; ++j) {
      const std::size_t k = g.index(i, j);
      point[k] = centre[i] + a * ((double(j) / (height - 1) - 0.5) * spec.width);
      normal[k] = nrm;
    }
  }
  // Tangents per grid step (velocity frame) by differences; a fold shows as a reversed frame.
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const int ia = std::max(0, i - 1), ib = std::min(width - 1, i + 1);
      const int ja = std::max(0, j - 1), jb = std::min(height - 1, j + 1);
      const std::size_t k = g.index(i, j);
      du[k] = (point[g.index(ib, j)] - point[g.index(ia, j)]) / double(ib - ia);
      dv[k] = (point[g.index(i, jb)] - point[g.index(i, ja)]) / double(jb - ja);
      if (dot(cross(dv[k], du[k]), normal[k]) <= 0) {
        std::ostringstream m;
        m << std::setprecision(4) << what << ".width: a strip " << spec.width
          << " wide folds over itself on the inside of a bend (at " << L * i / (width - 1) << " of "
          << L << " along the path); use a narrower strip or a wider bend";
        throw Error(m.str());
      }
    }
  g.point = BaseField(std::move(point));
  g.normal = BaseField(std::move(normal));
  g.du = BaseField(std::move(du));
  g.dv = BaseField(std::move(dv));
  return g;
}

}  // namespace wc
