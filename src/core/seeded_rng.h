#pragma once
// A 32-bit Mersenne Twister from a 64-bit seed. Seeds below 2^32 seed it
// directly, as every committed result was made; larger ones go through a
// seed_seq of both halves, so seeds differing only in their high half no
// longer share a stream (they did when the seed was cut to 32 bits).
#include <cstdint>
#include <random>

namespace hairlod {

inline std::mt19937 seeded_rng(std::uint64_t seed) {
  if (seed >> 32 == 0) return std::mt19937(static_cast<std::uint32_t>(seed));
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
  return std::mt19937(seq);
}

}  // namespace hairlod
