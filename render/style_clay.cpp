// clay: every surface (water included: opaque, no refraction) a grey Lambertian of albedo
// kClayAlbedo, path traced under the scene's sky and sun with global illumination — the
// lighting check.
#include "render/bsdf.h"
#include "render/style.h"

namespace wc {

namespace {
// 0.4: under the default sky and a sun of irradiance 3 a level plane reads ~0.5 (0.6 clipped
// to white with the standard view transform).
constexpr float kClayAlbedo = 0.4f;

class Clay final : public Style {
 public:
  StyleKind kind() const override { return StyleKind::PathTraced; }
  const Bsdf& material(const SurfaceHit&, const Bsdf&) const override { return *grey_; }

 private:
  std::unique_ptr<Bsdf> grey_ = make_lambert({kClayAlbedo, kClayAlbedo, kClayAlbedo});
};
}  // namespace

std::unique_ptr<Style> make_style_clay() {
  return std::make_unique<Clay>();
}

}  // namespace wc
