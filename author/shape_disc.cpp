// The disc and ring bases (thesis Section 4.6, Figure 4.12): grid column i at angle
// θ_i = 2π i/W, row j at radius r_j = inner + j·dr, dr = (outer - inner)/(H-1), so each row is
// one ring of vertices and a disc (inner = 0, row 0 collapses to the centre) blends with a
// ring around it along r as rows blend (Section 4.1). A point is (r cos θ, -r sin θ, z(r)):
// the image's counter-clockwise θ (y downward) is clockwise seen from above, so a disc cut
// from a patch (circular_resample.h) is not mirrored. Velocities on these grids are
// tangential (u) and radial (v) components in pixels per frame, one pixel being dr.
#include <algorithm>
#include <cmath>

#include "author/shape.h"
#include "core/error.h"

namespace wc {

namespace {

// z and dz/dr of the profile at radius fraction f.
void profile_at(const BaseSpec& spec, double f, double span, double& z, double& dzdr) {
  const auto& p = spec.profile;
  z = 0;
  dzdr = 0;
  if (p.empty()) return;
  if (p.size() == 1 || f <= p.front()[0]) {
    z = p.front()[1];
    return;
  }
  if (f >= p.back()[0]) {
    z = p.back()[1];
    return;
  }
  std::size_t k = 0;
  while (k + 2 < p.size() && f > p[k + 1][0]) ++k;
  const double df = p[k + 1][0] - p[k][0];
  const double a = (f - p[k][0]) / df;
  z = p[k][1] * (1 - a) + p[k + 1][1] * a;
  dzdr = (p[k + 1][1] - p[k][1]) / df / span;
}

}  // namespace

BaseGrid make_polar_grid(const BaseSpec& spec, int width, int height, const std::string& what) {
  const bool disc = spec.kind == BaseKind::Disc;
  const double inner = disc ? 0.0 : spec.inner_radius, outer = spec.outer_radius;
  if (!(outer > 0) || !std::isfinite(outer))
    throw Error(what + (disc ? ".radius" : ".outer_radius") + ": expected a positive number");
  if (!disc && (!(inner > 0) || !(inner < outer)))
    throw Error(what + ".inner_radius: expected a number in (0, outer_radius)");
  if (width < 3)
    throw Error(what + ": a disc or ring needs at least 3 columns around, got " +
                std::to_string(width));
  for (std::size_t k = 0; k < spec.profile.size(); ++k)
    if (!std::isfinite(spec.profile[k][0]) || !std::isfinite(spec.profile[k][1]) ||
        (k > 0 && !(spec.profile[k][0] > spec.profile[k - 1][0])))
      throw Error(what + ".profile[" + std::to_string(k) +
                  "]: radius fractions must be finite and increasing");
  BaseGrid g;
  g.kind = spec.kind;
  g.width = width;
  g.height = height;
  g.wrap_x = true;
  g.centre_row = disc;
  g.orientation = -1;
  const double span = outer - inner;
  const double dr = span / (height - 1);
  g.radius0_rows = inner / dr;
  const std::size_t n = std::size_t(width) * height;
  std::vector<Vec3d> point(n), normal(n), du(n), dv(n);
  for (int j = 0; j < height; ++j) {
    const double r = inner + j * dr;
    double z, dzdr;
    profile_at(spec, double(j) / (height - 1), span, z, dzdr);
    for (int i = 0; i < width; ++i) {
      const double th = 2.0 * M_PI * i / width;
      const Vec3d radial{std::cos(th), -std::sin(th), 0};
      const Vec3d tangential{-std::sin(th), -std::cos(th), 0};
      const std::size_t k = g.index(i, j);
      point[k] = radial * r + Vec3d{0, 0, z};
      normal[k] = normalize(Vec3d{0, 0, 1} - radial * dzdr);
      du[k] = tangential * dr;
      dv[k] = (radial + Vec3d{0, 0, dzdr}) * dr;
    }
  }
  g.point = BaseField(std::move(point));
  g.normal = BaseField(std::move(normal));
  g.du = BaseField(std::move(du));
  g.dv = BaseField(std::move(dv));
  return g;
}

}  // namespace wc
