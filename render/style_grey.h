// The grey the data styles (height, velocity) give what is not water: a headlight shading of
// the film's normal AOV, kGreyBase + kGreyGain |N·V| (the shape stays readable), and
// kGreyBackground where every sample escaped.
#pragma once
#include <cmath>

#include "render/camera.h"
#include "render/film.h"

namespace wc {

inline constexpr float kGreyBase = 0.25f, kGreyGain = 0.45f, kGreyBackground = 0.08f;

inline float surface_grey(const Camera& cam, const Film& film, int x, int y) {
  const std::size_t k = film.index(x, y);
  if (!(film.z[k] < kNoHitZ)) return kGreyBackground;
  const Ray r = cam.generate(float(x) + 0.5f, float(y) + 0.5f, {0.5f, 0.5f}, 0.5f);
  return kGreyBase + kGreyGain * std::fabs(dot(film.normal[k], r.d));
}

}  // namespace wc
