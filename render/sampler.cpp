// The deterministic sampler (pbrt-v4 IndependentSampler; the Sobol sequence in sobol.cpp) and
// the warps of a uniform sample.
// A sample's stream: PCG32 (O'Neill 2014, pbrt-v4 util/rng.h) on the sequence chosen by a hash
// of (pixel, seed), advanced by sample_index * 65536 so the streams of successive samples of a
// pixel never overlap for the first 65536 draws (pbrt's StartPixelSample).
#include "render/sampler.h"

#include <algorithm>
#include <cmath>

#include "render/rgb.h"
#include "render/sobol.h"

namespace wc {
namespace {

constexpr std::uint64_t kPcgMult = 0x5851f42d4c957f2dULL;
constexpr std::uint64_t kPcgDefaultState = 0x853c49e6748fea9bULL;

// 64-bit finaliser (pbrt-v4 MixBits, from Stafford's Mix13).
std::uint64_t mix_bits(std::uint64_t v) {
  v ^= v >> 31;
  v *= 0x7fb5d329728ea185ULL;
  v ^= v >> 27;
  v *= 0x81dadef4bc2dd44dULL;
  v ^= v >> 33;
  return v;
}

std::uint64_t hash_pixel(int px, int py, std::uint64_t seed) {
  std::uint64_t h = mix_bits(seed ^ 0x9e3779b97f4a7c15ULL);
  h = mix_bits(h ^ std::uint64_t(std::uint32_t(px)));
  h = mix_bits(h ^ (std::uint64_t(std::uint32_t(py)) << 32));
  return h;
}

}  // namespace

std::uint32_t Sampler::next_u32() {
  const std::uint64_t old = state_;
  state_ = old * kPcgMult + inc_;
  const auto xorshifted = std::uint32_t(((old >> 18u) ^ old) >> 27u);
  const auto rot = std::uint32_t(old >> 59u);
  return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
}

Sampler::Sampler(std::uint64_t seed, int px, int py, int sample_index, SampleSequence sequence) {
  if (sequence == SampleSequence::Sobol) {
    sobol_ = true;
    key_ = hash_pixel(px, py, seed);
    index_ = reverse_index(std::uint32_t(std::max(sample_index, 0)));
    return;
  }
  // SetSequence(hash): pbrt-v4's PCG32::SetSequence with its default offset.
  const std::uint64_t seq = hash_pixel(px, py, seed);
  state_ = 0u;
  inc_ = (seq << 1u) | 1u;
  next_u32();
  state_ += mix_bits(seq ^ kPcgDefaultState);
  next_u32();
  // Advance(sample_index * 65536): jump ahead in O(log n) (Brown, "Random number generation
  // with arbitrary strides").
  std::uint64_t delta = std::uint64_t(std::uint32_t(std::max(sample_index, 0))) << 16u;
  std::uint64_t cur_mult = kPcgMult, cur_plus = inc_, acc_mult = 1u, acc_plus = 0u;
  while (delta > 0) {
    if (delta & 1u) {
      acc_mult *= cur_mult;
      acc_plus = acc_plus * cur_mult + cur_plus;
    }
    cur_plus = (cur_mult + 1u) * cur_plus;
    cur_mult *= cur_mult;
    delta >>= 1u;
  }
  state_ = acc_mult * state_ + acc_plus;
}

void Sampler::seek(std::uint32_t dimension) {
  dim_ = dimension;
}

float Sampler::get1d() {
  if (sobol_) return fraction_to_float(sobol_owen_1d(index_, mix_bits(key_ + dim_++)));
  constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;
  return std::min(kOneMinusEpsilon, float(next_u32()) * 0x1p-32f);
}

Vec2f Sampler::get2d() {
  if (sobol_) {
    const auto p = sobol_owen_2d(index_, mix_bits(key_ + dim_++));
    return {fraction_to_float(p[0]), fraction_to_float(p[1])};
  }
  const float a = get1d();
  const float b = get1d();
  return {a, b};
}

Vec2f sample_uniform_disk(Vec2f u) {
  // Shirley-Chiu concentric mapping.
  const float ox = 2.f * u.x - 1.f, oy = 2.f * u.y - 1.f;
  if (ox == 0.f && oy == 0.f) return {0.f, 0.f};
  float r, theta;
  if (std::abs(ox) > std::abs(oy)) {
    r = ox;
    theta = (kPi / 4.f) * (oy / ox);
  } else {
    r = oy;
    theta = kPi / 2.f - (kPi / 4.f) * (ox / oy);
  }
  return {r * std::cos(theta), r * std::sin(theta)};
}

Vec3f sample_cosine_hemisphere(Vec2f u) {
  const Vec2f d = sample_uniform_disk(u);
  const float z = std::sqrt(std::max(0.f, 1.f - d.x * d.x - d.y * d.y));
  return {d.x, d.y, z};
}

Vec3f sample_uniform_cone(Vec2f u, float cos_max) {
  const float cos_t = (1.f - u.x) + u.x * cos_max;
  const float sin_t = std::sqrt(std::max(0.f, 1.f - cos_t * cos_t));
  const float phi = 2.f * kPi * u.y;
  return {std::cos(phi) * sin_t, std::sin(phi) * sin_t, cos_t};
}

}  // namespace wc
