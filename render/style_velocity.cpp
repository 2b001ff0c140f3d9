// velocity: the water's velocity projected to the horizontal plane (world x, y; world units
// per second) through the Middlebury colour wheel of recon's `view` (core/flow_color.h): the
// hue its direction as seen from above (world +x to the right, +y up the image: flow_color's
// (vx, -vy)), the saturation its speed over the frame's largest horizontal water speed (the
// wheel's radius). What is not water is grey (style_grey.h). Primary hit, display referred.
// shade() stores per sample (vx, vy, 1) for water and 0 otherwise; post_process divides by the
// water fraction f, colours f wheel + (1 - f) grey, records the radius in the film's metadata
// (`watercast:velocity_max`, written into the image) and prints it on stderr unless --quiet.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/flow_color.h"
#include "core/progress.h"
#include "render/style.h"
#include "render/style_grey.h"

namespace wc {

namespace {
class Velocity final : public Style {
 public:
  StyleKind kind() const override { return StyleKind::PrimaryHit; }
  bool display_referred() const override { return true; }

  Rgb shade(const ShadeContext&, const Ray&, const SurfaceHit& hit, Sampler&) const override {
    if (hit.valid && hit.kind == SurfaceKind::Water) return {hit.velocity.x, hit.velocity.y, 1.f};
    return {};
  }

  void post_process(const ShadeContext& ctx, Film& film) const override {
    float vmax = 0.f;
    bool any = false;
    for (const Rgb& b : film.beauty)
      if (b.z > 0.f) any = true, vmax = std::max(vmax, std::hypot(b.x, b.y) / b.z);
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) {
        const std::size_t k = film.index(x, y);
        const Rgb b = film.beauty[k];
        const float f = std::clamp(b.z, 0.f, 1.f);
        const float g = surface_grey(ctx.camera, film, x, y);
        Rgb c{g, g, g};
        if (f > 0.f) {
          const float inv = vmax > 0.f ? 1.f / (vmax * b.z) : 0.f;
          const Rgb8 w = flow_color(b.x * inv, -b.y * inv);
          c = Rgb{float(w.r), float(w.g), float(w.b)} * (f / 255.f) + c * (1.f - f);
        }
        film.beauty[k] = c;
      }
    char line[64];
    std::snprintf(line, sizeof line, "%.6g", double(vmax));
    film.metadata["watercast:velocity_max"] = any ? line : "none";
    if (!Progress::quiet()) {
      if (any)
        std::fprintf(
            stderr,
            "velocity: wheel radius %.4g world units/s (the largest horizontal water speed)\n",
            double(vmax));
      else
        std::fprintf(stderr, "velocity: no water in view\n");
    }
  }
};
}  // namespace

std::unique_ptr<Style> make_style_velocity() {
  return std::make_unique<Velocity>();
}

}  // namespace wc
