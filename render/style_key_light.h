// The key light of the non-photoreal styles (toon, wireframe): the strongest of the scene's
// concentrated lights — delta lights (point, a sun of zero angle) and lights whose sampling
// density exceeds kConcentratedPdf sr^-1 (a sun's cone); the sky and an HDRI are never a key
// light. With none, an overhead light of unit radiance.
#pragma once
#include "render/hit.h"

namespace wc {

class LightSet;

inline constexpr float kConcentratedPdf = 10.f;  // sr^-1: a cone narrower than ~0.1 sr

struct KeyLight {
  Vec3f wi{0, 0, 1};  // unit direction towards the light
  float distance = std::numeric_limits<float>::infinity();
  Rgb L{1, 1, 1};
  bool from_scene = false;  // false: the overhead fallback
};

// The key light as seen from p (its centre: the sample at u = (0.5, 0.5)).
KeyLight key_light(const LightSet& lights, const Vec3f& p);

}  // namespace wc
