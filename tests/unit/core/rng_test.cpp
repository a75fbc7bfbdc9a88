// Rng: oracle = the xoshiro256** definition itself (determinism, state round trip) and the
// uniform distribution's moments (mean 1/2, variance 1/12 within 5 sigma for 1e5 draws).
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"

TEST(Rng, SameSeedSameSequenceAndStateRoundTrip) {
  ibdem::Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
  ibdem::Rng c(7);
  c.set_state(a.state());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), c.next_u64());
}

TEST(Rng, UniformMoments) {
  ibdem::Rng r(1);
  const int n = 100000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    s += u;
    s2 += u * u;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
}
