#pragma once
// Seeding of Sim2D's random streams: one std::mt19937_64 per robot and purpose, derived from
// the scenario seed, so adding a robot or a sensor does not change the others' streams.

#include <cstdint>
#include <random>

namespace cuefusion::sim2d {

/// What a random stream is for (part of its seed).
enum class RngPurpose : std::uint64_t { controller = 1, sonar = 2, odometry = 3, camera = 4 };

/// splitmix64: spreads nearby seeds far apart.
inline std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

/// The random stream of one robot (or -1: the world) for one purpose.
inline std::mt19937_64 makeRng(std::uint64_t scenario_seed, int robot_id, RngPurpose purpose) {
  const std::uint64_t robot = static_cast<std::uint64_t>(static_cast<std::int64_t>(robot_id) + 1);
  return std::mt19937_64(
      mixSeed(mixSeed(scenario_seed) ^ mixSeed(robot << 8U ^ static_cast<std::uint64_t>(purpose))));
}

}  // namespace cuefusion::sim2d
