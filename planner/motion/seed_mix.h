#pragma once
// One seed-spreading function for every OMPL generator the project seeds (the roadmap's sampler,
// the benchmark's OMPL runs), so nearby user seeds give unrelated streams everywhere alike.

#include <cstdint>

namespace attache::motion {

/// splitmix64 finaliser folded to OMPL's 32-bit seeds; never 0, which OMPL treats as "unset".
inline std::uint32_t mix_seed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return static_cast<std::uint32_t>(x) | 1u;
}

}  // namespace attache::motion
