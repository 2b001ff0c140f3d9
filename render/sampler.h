// Deterministic sampling (pbrt-v4 samplers.h, IndependentSampler): the random stream of a
// sample is a pure function of (seed, pixel, sample index), so an image is bit-identical
// whatever the thread count and tile order, and --seed changes it. PCG32 (O'Neill 2014)
// seeded from a hash of the four numbers.
#pragma once
#include <cstdint>

#include "core/mesh.h"

namespace wc {

class Sampler {
 public:
  Sampler() = default;  // a placeholder to assign to (integrator.cpp's per-pixel array)
  Sampler(std::uint64_t seed, int px, int py, int sample_index);
  float get1d();  // uniform in [0, 1)
  Vec2f get2d();

 private:
  std::uint64_t state_ = 0, inc_ = 0;
  std::uint32_t next_u32();
};

// Warps of a uniform 2-D sample (pbrt-v4 sampling.h).
Vec3f sample_cosine_hemisphere(Vec2f u);  // local frame, z up; pdf cos(theta)/pi
Vec2f sample_uniform_disk(Vec2f u);       // concentric mapping, unit disk
// Uniform in the cone of directions within `cos_max` of +z (local frame); pdf 1/(2pi(1-cos_max)).
Vec3f sample_uniform_cone(Vec2f u, float cos_max);

// The power heuristic (beta = 2) for multiple importance sampling.
inline float power_heuristic(float pdf_a, float pdf_b) {
  const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0.f ? a / (a + b) : 0.f;
}

}  // namespace wc
