// height: the water's height above its rest level (SurfaceHit::height: world z minus the
// lowest point of the placed base at rest, World::rest_z; exact for bases placed without
// tilt) through the viridis colour ramp; what is not water is grey (style_grey.h). Primary
// hit, display referred. shade() stores per sample (height, 1, 0) for water and 0 otherwise,
// so a pixel's mean holds its water fraction f and mean height; post_process maps the
// pixels' heights from the frame's own range [min, max] over water pixels to the ramp,
// f ramp + (1 - f) grey, records the range in the film's metadata (`watercast:height_range`,
// written into the image) and prints it on stderr unless --quiet.
//
// The ramp: viridis (van der Walt & Smith, matplotlib 2.0, 2015; the table
// matplotlib/_cm_listed.py `_viridis_data`), its 256 entries sampled at indices
// round(25.5 k), k = 0..10, interpolated linearly.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/progress.h"
#include "render/style.h"
#include "render/style_grey.h"

namespace wc {

Rgb height_ramp(float t);  // the viridis ramp at t in [0, 1] (clamped); also for the test

namespace {
constexpr float kViridis[11][3] = {
    {0.267004f, 0.004874f, 0.329415f}, {0.282623f, 0.140926f, 0.457517f},
    {0.253935f, 0.265254f, 0.529983f}, {0.206756f, 0.371758f, 0.553117f},
    {0.163625f, 0.471133f, 0.558148f}, {0.127568f, 0.566949f, 0.550556f},
    {0.134692f, 0.658636f, 0.517649f}, {0.266941f, 0.748751f, 0.440573f},
    {0.477504f, 0.821444f, 0.318195f}, {0.741388f, 0.873449f, 0.149561f},
    {0.993248f, 0.906157f, 0.143936f}};

class Height final : public Style {
 public:
  StyleKind kind() const override { return StyleKind::PrimaryHit; }
  bool display_referred() const override { return true; }

  Rgb shade(const ShadeContext&, const Ray&, const SurfaceHit& hit, Sampler&) const override {
    if (hit.valid && hit.kind == SurfaceKind::Water) return {hit.height, 1.f, 0.f};
    return {};
  }

  void post_process(const ShadeContext& ctx, Film& film) const override {
    float lo = INFINITY, hi = -INFINITY;
    for (const Rgb& b : film.beauty)
      if (b.y > 0.f) lo = std::min(lo, b.x / b.y), hi = std::max(hi, b.x / b.y);
    const bool any = lo <= hi;
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) {
        const std::size_t k = film.index(x, y);
        const float f = std::clamp(film.beauty[k].y, 0.f, 1.f);
        const float g = surface_grey(ctx.camera, film, x, y);
        Rgb c{g, g, g};
        if (f > 0.f) {
          const float h = film.beauty[k].x / film.beauty[k].y;
          c = height_ramp(hi > lo ? (h - lo) / (hi - lo) : 0.5f) * f + c * (1.f - f);
        }
        film.beauty[k] = c;
      }
    char line[160];
    if (any)
      std::snprintf(line, sizeof line, "%.6g %.6g", double(lo), double(hi));
    else
      std::snprintf(line, sizeof line, "none");
    film.metadata["watercast:height_range"] = line;
    if (!Progress::quiet()) {
      if (any)
        std::fprintf(stderr,
                     "height: water %.4g to %.4g world units above rest (viridis ramp ends)\n",
                     double(lo), double(hi));
      else
        std::fprintf(stderr, "height: no water in view\n");
    }
  }
};
}  // namespace

// The viridis ramp at t in [0, 1] (clamped).
Rgb height_ramp(float t) {
  const float x = std::clamp(t, 0.f, 1.f) * 10.f;
  const int i = std::min(int(x), 9);
  const float a = x - float(i);
  return Rgb{kViridis[i][0], kViridis[i][1], kViridis[i][2]} * (1.f - a) +
         Rgb{kViridis[i + 1][0], kViridis[i + 1][1], kViridis[i + 1][2]} * a;
}

std::unique_ptr<Style> make_style_height() {
  return std::make_unique<Height>();
}

}  // namespace wc
