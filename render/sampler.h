// Deterministic sampling (pbrt-v4 samplers.h): the values of a sample are a pure function of
// (seed, pixel, sample index, which draw), so an image is bit-identical whatever the thread
// count and tile order, and --seed changes it. Two sequences (render.sampler):
//   Independent: PCG32 (O'Neill 2014) seeded from a hash of the four numbers (pbrt-v4's
//                IndependentSampler);
//   Sobol:       each draw (get1d or get2d) is its own dimension pair of Owen-scrambled Sobol
//                points (sobol.h), keyed by (seed, pixel, draw number); the pixel's samples
//                0..N-1 are the first N points of that pair: stratified in 2-D at every
//                power-of-two N (a (0,2)-sequence), 1-D stratified for get1d, and scrambled
//                independently per pixel and per draw (pbrt-v4's PaddedSobolSampler).
#pragma once
#include <cstdint>

#include "core/vecmath.h"

namespace wc {

enum class SampleSequence { Independent, Sobol };

class Sampler {
 public:
  Sampler() = default;  // a placeholder to assign to (integrator.cpp's per-pixel array)
  Sampler(std::uint64_t seed, int px, int py, int sample_index,
          SampleSequence seq = SampleSequence::Independent);
  float get1d();  // uniform in [0, 1)
  Vec2f get2d();
  // Sobol: the next draw is draw `dimension` (the integrator gives each path vertex its own
  // fixed range, so a pixel's samples use the same pairs for the same decisions whatever the
  // path did before). Independent: nothing (the stream goes on).
  void seek(std::uint32_t dimension);

 private:
  std::uint64_t state_ = 0, inc_ = 0;  // PCG32
  std::uint64_t key_ = 0;              // Sobol: the hash of (seed, pixel)
  std::uint32_t index_ = 0, dim_ = 0;  // Sobol: the reversed sample index, the next draw
  bool sobol_ = false;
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
