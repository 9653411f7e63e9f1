#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace ob {

//! One step of SplitMix64: a good 64-bit mixer, used to derive independent seeds.
constexpr std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

//! A seed for one named random stream (e.g. "lidar", "world.grass") of a run with `seed`.
//! Each consumer draws from its own stream, so adding a sensor or a draw in one module does not
//! shift the numbers of another: same scenario + seed = same numbers.
constexpr std::uint64_t deriveSeed(std::uint64_t seed, std::string_view stream) {
  std::uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a over the stream name
  for (char c : stream) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ULL;
  }
  return splitMix64(seed ^ splitMix64(h));
}

//! The project's random engine (STYLE.md rule 7).
using Rng = std::mt19937_64;

inline Rng makeRng(std::uint64_t seed, std::string_view stream) { return Rng(deriveSeed(seed, stream)); }

}  // namespace ob
