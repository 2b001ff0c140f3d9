// Owen-scrambled Sobol pairs (Burley 2020, "Practical Hash-based Owen Scrambling", JCGT 9(4)):
// the first two dimensions of the Sobol sequence, a (0,2)-sequence in base 2, with the sample
// index shuffled and both coordinates scrambled by hash-based nested uniform (Owen)
// permutations. Every aligned block of 2^m indices of a (0,2)-sequence is a (0,m,2)-net: each
// elementary interval of area 2^-m holds exactly one point; the index shuffle is itself a
// nested permutation, so a block of 2^m indices from 0 maps to an aligned block and the
// first 2^m points of any key form a net. Higher dimensions are "padded": each dimension pair
// gets its own key (its own shuffle), which decorrelates the pairs (Burley section 4; pbrt-v4's
// PaddedSobolSampler).
#pragma once
#include <array>
#include <cstdint>

namespace wc {

// The sample index as the functions below take it: its bits reversed (computed once a sample).
std::uint32_t reverse_index(std::uint32_t index);
// The 2-D point of sample reverse_index(i) of the scrambled Sobol pair `key` (a well-mixed
// 64-bit hash: its halves seed the index shuffle and the scrambles), as 32-bit fractions
// (x / 2^32).
std::array<std::uint32_t, 2> sobol_owen_2d(std::uint32_t reversed_index, std::uint64_t key);
// Its first coordinate alone (the same value, less work).
std::uint32_t sobol_owen_1d(std::uint32_t reversed_index, std::uint64_t key);

// A 32-bit fraction as a float in [0, 1): its top 24 bits, exactly (no rounding up to 1 or
// across an interval boundary).
inline float fraction_to_float(std::uint32_t x) {
  return float(x >> 8) * 0x1p-24f;
}

}  // namespace wc
