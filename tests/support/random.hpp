// Seeded random inputs for the property tests. The seed comes from TETFRONT_TEST_SEED when set
// (to replay a failure) and is printed by every test that uses it.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace tetfront::test {

inline std::uint64_t test_seed() {
  static const std::uint64_t seed = [] {
    const char* env = std::getenv("TETFRONT_TEST_SEED");
    return env ? std::strtoull(env, nullptr, 0) : std::uint64_t{20261214};
  }();
  return seed;
}

/// A generator seeded from the test seed and a per-test salt; records the seed in the output.
inline std::mt19937_64 seeded_rng(std::uint64_t salt) {
  const std::uint64_t seed = test_seed();
  ::testing::Test::RecordProperty("seed", std::to_string(seed));
  std::cout << "[ seed     ] " << seed << " (replay with TETFRONT_TEST_SEED=" << seed << ")\n";
  return std::mt19937_64(seed ^ (salt * 0x9E3779B97F4A7C15ull));
}

}  // namespace tetfront::test
