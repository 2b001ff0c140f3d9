// normals: the world-space shading normal of the first hit as a colour, 0.5 (n + 1) (x red, y
// green, z blue; a flat water surface is (0.5, 0.5, 1)); black where the ray escapes. Display
// referred: 8-bit files hold the values as they are.
#include "render/style.h"

namespace wc {

namespace {
class Normals final : public Style {
 public:
  StyleKind kind() const override { return StyleKind::PrimaryHit; }
  bool display_referred() const override { return true; }
  Rgb shade(const ShadeContext&, const Ray& ray, const SurfaceHit& hit, Sampler&) const override {
    if (!hit.valid) return {};
    // Two-sided surfaces (the set, objects) show the side the camera sees.
    Vec3f n = hit.sp.n;
    if (hit.kind != SurfaceKind::Water && dot(n, ray.d) > 0) n = -n;
    return Rgb((n + Vec3f(1, 1, 1)) * 0.5f);
  }
};
}  // namespace

std::unique_ptr<Style> make_style_normals() {
  return std::make_unique<Normals>();
}

}  // namespace wc
