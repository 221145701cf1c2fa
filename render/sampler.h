#pragma once
// Owen-scrambled Sobol samples (Burley 2020, "Practical Hash-based Owen Scrambling"), seeded
// from (pixel, frame, seed) and indexed by the sample number, so a pixel's samples depend on
// nothing else: the same settings give bit-identical pixels for any thread count, tile size or
// machine.
//
// Each request takes the next "slot" of the path's sample vector. A slot is a 1D, 2D or 4D
// point of the first Sobol dimensions (direction numbers from Joe & Kuo), its sample index
// shuffled by a nested uniform scramble and its coordinates Owen-scrambled, both with hashes of
// (pixel seed, slot): slots are independent padded copies (Burley section 4), and every slot's
// first 2^k samples stratify like a (0,k,2)-net.

#include <cstdint>

#include "render/math.h"

namespace liondance::render {

namespace sobol {
// The raw (unscrambled) Sobol point `index` in dimension `dim` (0..3) as a 32-bit fraction.
uint32_t sample(uint32_t index, int dim);
uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed);
uint32_t hash(uint32_t x);
uint32_t hash_combine(uint32_t seed, uint32_t v);
// x / 2^32 rounded down to a float in [0, 1).
float to_unit_float(uint32_t x);
}  // namespace sobol

struct Sample4 {
  float v[4];
};

class Sampler {
 public:
  Sampler(int pixel_x, int pixel_y, uint32_t sample_index, int frame, uint32_t seed);

  float get1d();
  Vec2 get2d();
  Sample4 get4d();
  uint32_t slot() const { return slot_; }

 private:
  uint32_t next_seed() { return sobol::hash_combine(pixel_seed_, slot_++); }
  uint32_t pixel_seed_;
  uint32_t index_;
  uint32_t slot_ = 0;
};

}  // namespace liondance::render
