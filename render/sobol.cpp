// Owen-scrambled Sobol pairs (see sobol.h; Burley 2020). The Sobol generator matrices of the
// first two dimensions: dimension 0 is the identity on the reversed bits (van der Corput),
// dimension 1 the upper-triangular Pascal matrix mod 2, whose column k (direction number v_k)
// is v_{k-1} xor (v_{k-1} >> 1) from v_0 = 2^31 (Joe and Kuo's m_k = 1, 3, 5, 15, 17, 51, ...).
#include "render/sobol.h"

namespace wc {
namespace {

constexpr std::array<std::uint32_t, 32> pascal_directions() {
  std::array<std::uint32_t, 32> v{};
  v[0] = 0x80000000u;
  for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] >> 1);
  return v;
}
constexpr std::array<std::uint32_t, 32> kDim1 = pascal_directions();

std::uint32_t reverse_bits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

std::uint32_t sobol_dim1(std::uint32_t index) {
  std::uint32_t x = 0;
  for (int k = 0; index; ++k, index >>= 1)
    if (index & 1u) x ^= kDim1[std::size_t(k)];
  return x;
}

// A hash of x in which output bit j depends only on input bits 0..j (additions, products by
// odd numbers and x ^= x * even all carry upwards only) and which is a bijection: a
// Laine-Karras style permutation (Burley's, with the constants of Vegdahl's revision). Applied
// to reversed bits, each digit of the fraction is flipped by a function of the digits above
// it: a nested uniform scramble.
std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits(laine_karras(reverse_bits(x), seed));
}

std::uint32_t hash_seed(std::uint64_t key, std::uint64_t salt) {
  std::uint64_t v = key ^ (salt * 0x9e3779b97f4a7c15ULL);
  v ^= v >> 31;
  v *= 0x7fb5d329728ea185ULL;
  v ^= v >> 27;
  v *= 0x81dadef4bc2dd44dULL;
  v ^= v >> 33;
  return std::uint32_t(v);
}

}  // namespace

std::array<std::uint32_t, 2> sobol_owen_2d(std::uint32_t index, std::uint64_t key) {
  const std::uint32_t i = nested_uniform_scramble(index, hash_seed(key, 1));
  return {nested_uniform_scramble(reverse_bits(i), hash_seed(key, 2)),
          nested_uniform_scramble(sobol_dim1(i), hash_seed(key, 3))};
}

}  // namespace wc
