// Owen-scrambled Sobol pairs (see sobol.h; Burley 2020). The Sobol generator matrices of the
// first two dimensions: dimension 0 is the identity on the reversed bits (van der Corput),
// dimension 1 the upper-triangular Pascal matrix mod 2, whose column k (direction number v_k)
// is v_{k-1} xor (v_{k-1} >> 1) from v_0 = 2^31 (Joe and Kuo's m_k = 1, 3, 5, 15, 17, 51, ...).
// A nested uniform scramble of a fraction x is reverse(P(reverse(x))), P a hash whose output
// bit j depends only on input bits 0..j; the reversals are folded where they cancel, and the
// Pascal matrix is applied by byte tables of its bit-reversed columns.
#include "render/sobol.h"

namespace wc {
namespace {

std::uint32_t reverse_bits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

constexpr std::uint32_t reverse_constexpr(std::uint32_t x) {
  std::uint32_t r = 0;
  for (int b = 0; b < 32; ++b) r |= ((x >> b) & 1u) << (31 - b);
  return r;
}

// kTable[t][byte]: the xor of the reversed direction numbers v_{8t + k} over the set bits k of
// byte, so reverse(sobol_dim1(i)) is the xor of four lookups.
struct PascalTables {
  std::uint32_t t[4][256];
};
constexpr PascalTables make_tables() {
  std::uint32_t v[32] = {};
  v[0] = 0x80000000u;
  for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] >> 1);
  PascalTables p{};
  for (int t = 0; t < 4; ++t)
    for (int b = 0; b < 256; ++b) {
      std::uint32_t x = 0;
      for (int k = 0; k < 8; ++k)
        if ((b >> k) & 1) x ^= reverse_constexpr(v[8 * t + k]);
      p.t[t][b] = x;
    }
  return p;
}
constexpr PascalTables kPascal = make_tables();

std::uint32_t reversed_sobol_dim1(std::uint32_t i) {
  return kPascal.t[0][i & 0xffu] ^ kPascal.t[1][(i >> 8) & 0xffu] ^
         kPascal.t[2][(i >> 16) & 0xffu] ^ kPascal.t[3][i >> 24];
}

// A hash of x in which output bit j depends only on input bits 0..j (additions, products by
// odd numbers and x ^= x * even all carry upwards only) and which is a bijection: a
// Laine-Karras style permutation (Burley's, with the constants of Vegdahl's revision).
std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

// A 32-bit finaliser (Wellons' lowbias32): the third seed from the key.
std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// The shuffled index: a nested uniform scramble of the index.
std::uint32_t shuffled(std::uint32_t reversed_index, std::uint64_t key) {
  return reverse_bits(laine_karras(reversed_index, std::uint32_t(key)));
}

}  // namespace

std::uint32_t reverse_index(std::uint32_t index) {
  return reverse_bits(index);
}

std::uint32_t sobol_owen_1d(std::uint32_t reversed_index, std::uint64_t key) {
  // Dimension 0 of the shuffled index i is reverse(i); its scramble reverse(P(i)).
  return reverse_bits(laine_karras(shuffled(reversed_index, key), std::uint32_t(key >> 32)));
}

std::array<std::uint32_t, 2> sobol_owen_2d(std::uint32_t reversed_index, std::uint64_t key) {
  const std::uint32_t i = shuffled(reversed_index, key);
  return {reverse_bits(laine_karras(i, std::uint32_t(key >> 32))),
          reverse_bits(laine_karras(reversed_sobol_dim1(i), hash32(std::uint32_t(key >> 32))))};
}

}  // namespace wc
