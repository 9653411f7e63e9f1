#include "common/random.hpp"

#include <gtest/gtest.h>

namespace ob {
namespace {

TEST(Random, StreamsAreIndependentAndReproducible) {
  EXPECT_EQ(deriveSeed(1, "lidar"), deriveSeed(1, "lidar"));
  EXPECT_NE(deriveSeed(1, "lidar"), deriveSeed(1, "camera"));
  EXPECT_NE(deriveSeed(1, "lidar"), deriveSeed(2, "lidar"));
  auto a = makeRng(7, "x");
  auto b = makeRng(7, "x");
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
}

TEST(Random, KnownValueGuardsAgainstAccidentalChanges) {
  // Changing the derivation changes every number the project reports; this pins it.
  static_assert(splitMix64(0) == 0xE220A8397B1DCDAFULL);
}

}  // namespace
}  // namespace ob
