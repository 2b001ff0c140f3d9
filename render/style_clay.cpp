// clay: every surface (water included: opaque, no refraction) a grey Lambertian of albedo
// kClayAlbedo, path traced under the scene's sky and sun with global illumination — the
// lighting check.
#include "render/bsdf.h"
#include "render/style.h"

namespace wc {

namespace {
constexpr float kClayAlbedo = 0.6f;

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
