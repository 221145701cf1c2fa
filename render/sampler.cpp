#include "render/sampler.h"

#include <array>

namespace liondance::render {

namespace sobol {

namespace {

// Direction numbers V[d][bit] for the first four Sobol dimensions: dimension 0 is van der
// Corput; 1..3 use Joe & Kuo's new-joe-kuo-6.21201 table (s, a, m): (1, 0, {1}),
// (2, 1, {1, 3}), (3, 1, {1, 3, 1}).
struct Directions {
  std::array<std::array<uint32_t, 32>, 4> v{};
  constexpr Directions() {
    for (int bit = 0; bit < 32; ++bit)
      v[0][size_t(bit)] = 1u << (31 - bit);
    struct Poly {
      int s;
      uint32_t a;
      uint32_t m[3];
    };
    constexpr Poly polys[3] = {{1, 0, {1, 0, 0}}, {2, 1, {1, 3, 0}}, {3, 1, {1, 3, 1}}};
    for (int d = 1; d < 4; ++d) {
      const Poly& p = polys[d - 1];
      auto& dir = v[size_t(d)];
      for (int i = 0; i < 32; ++i) {
        if (i < p.s) {
          dir[size_t(i)] = p.m[i] << (31 - i);
          continue;
        }
        uint32_t x = dir[size_t(i - p.s)] ^ (dir[size_t(i - p.s)] >> p.s);
        for (int k = 1; k < p.s; ++k)
          if ((p.a >> (p.s - 1 - k)) & 1u) x ^= dir[size_t(i - k)];
        dir[size_t(i)] = x;
      }
    }
  }
};

constexpr Directions kDirections;

uint32_t reverse_bits(uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4);
  x = ((x >> 8) & 0x00FF00FFu) | ((x & 0x00FF00FFu) << 8);
  return (x >> 16) | (x << 16);
}

// Burley's improved Laine-Karras hash: each output bit depends only on the same and lower
// input bits, which (between bit reversals) is an Owen scramble.
uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// The generator matrix applied one index byte at a time: bytes[d][k][b] is the XOR of the
// direction numbers of the set bits of b placed at byte k. Shuffled indices use all 32 bits, so
// four lookups replace up to 32 conditional XORs; the values are exactly the same.
struct ByteTables {
  std::array<std::array<std::array<uint32_t, 256>, 4>, 4> bytes{};
  constexpr ByteTables() {
    for (size_t d = 0; d < 4; ++d)
      for (size_t k = 0; k < 4; ++k)
        for (size_t b = 0; b < 256; ++b) {
          uint32_t x = 0;
          for (size_t bit = 0; bit < 8; ++bit)
            if ((b >> bit) & 1u) x ^= kDirections.v[d][8 * k + bit];
          bytes[d][k][b] = x;
        }
  }
};

constexpr ByteTables kByteTables;

}  // namespace

uint32_t sample(uint32_t index, int dim) {
  const auto& t = kByteTables.bytes[size_t(dim)];
  return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^
         t[3][index >> 24];
}

uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// "lowbias32" by Chris Wellons: a well-mixing 32-bit integer hash.
uint32_t hash(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

uint32_t hash_combine(uint32_t seed, uint32_t v) {
  return hash(seed ^ (v + 0x9e3779b9u + (seed << 6) + (seed >> 2)));
}

float to_unit_float(uint32_t x) {
  return float(x >> 8) * 0x1p-24f;
}

}  // namespace sobol

Sampler::Sampler(int pixel_x, int pixel_y, uint32_t sample_index, int frame, uint32_t seed)
    : index_(sample_index) {
  uint32_t h = sobol::hash(seed);
  h = sobol::hash_combine(h, uint32_t(pixel_x));
  h = sobol::hash_combine(h, uint32_t(pixel_y));
  h = sobol::hash_combine(h, uint32_t(frame));
  pixel_seed_ = h;
}

float Sampler::get1d() {
  const uint32_t seed = next_seed();
  const uint32_t i = sobol::nested_uniform_scramble(index_, seed);
  return sobol::to_unit_float(
      sobol::nested_uniform_scramble(sobol::sample(i, 0), sobol::hash_combine(seed, 0)));
}

Vec2 Sampler::get2d() {
  const uint32_t seed = next_seed();
  const uint32_t i = sobol::nested_uniform_scramble(index_, seed);
  Vec2 p;
  p.x = sobol::to_unit_float(
      sobol::nested_uniform_scramble(sobol::sample(i, 0), sobol::hash_combine(seed, 0)));
  p.y = sobol::to_unit_float(
      sobol::nested_uniform_scramble(sobol::sample(i, 1), sobol::hash_combine(seed, 1)));
  return p;
}

Sample4 Sampler::get4d() {
  const uint32_t seed = next_seed();
  const uint32_t i = sobol::nested_uniform_scramble(index_, seed);
  Sample4 p;
  for (int d = 0; d < 4; ++d)
    p.v[d] = sobol::to_unit_float(sobol::nested_uniform_scramble(
        sobol::sample(i, d), sobol::hash_combine(seed, uint32_t(d))));
  return p;
}

}  // namespace liondance::render
