#pragma once
// q = (s1, s2, s3, s4): the pile under each of the lion's four legs.

#include <array>
#include <cstdint>
#include <string>

namespace liondance::planner {

// The paper's legs 1-4, in this order.
enum Leg : int { kHeadLeft = 0, kHeadRight = 1, kTailLeft = 2, kTailRight = 3 };
inline constexpr int kLegCount = 4;

const char* leg_name(int leg);  // "head-left", ...

using PileIndex = std::uint32_t;

struct Configuration {
  std::array<PileIndex, kLegCount> legs{};

  PileIndex operator[](int leg) const { return legs[leg]; }
  PileIndex& operator[](int leg) { return legs[leg]; }
  friend bool operator==(const Configuration&, const Configuration&) = default;

  // Four 16-bit indices packed into one key (fields are limited to 65,535 piles).
  std::uint64_t key() const {
    return std::uint64_t(legs[0]) | std::uint64_t(legs[1]) << 16 | std::uint64_t(legs[2]) << 32 |
           std::uint64_t(legs[3]) << 48;
  }
  static Configuration from_key(std::uint64_t k) {
    return {{PileIndex(k & 0xffff), PileIndex(k >> 16 & 0xffff), PileIndex(k >> 32 & 0xffff),
             PileIndex(k >> 48 & 0xffff)}};
  }
};

inline constexpr std::size_t kMaxPiles = 65535;

std::string to_string(const Configuration& q);  // "[s1, s2, s3, s4]"

}  // namespace liondance::planner
