// The key light of the non-photoreal styles (see style_key_light.h).
#include "render/style_key_light.h"

#include "render/lights.h"

namespace wc {

KeyLight key_light(const LightSet& lights, const Vec3f& p) {
  KeyLight k;
  float best = 0.f;
  for (const auto& light : lights.lights()) {
    const LightSample s = light->sample(p, {0.5f, 0.5f});
    const bool concentrated = light->is_delta() || s.delta || s.pdf > kConcentratedPdf;
    if (!concentrated || is_black(s.L) || light->power() <= best) continue;
    best = light->power();
    k.wi = s.wi;
    k.distance = s.distance;
    k.L = s.L;
    k.from_scene = true;
  }
  return k;
}

}  // namespace wc
