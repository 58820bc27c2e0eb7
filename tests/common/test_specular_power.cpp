// SPDX-License-Identifier: Apache-2.0
// specular_power (common/shading/specular_power.h) against std::pow in double, over the cosines and
// exponents Blinn-Phong uses.
#include <gtest/gtest.h>

#include <cmath>

#include "common/shading/specular_power.h"

namespace rvr {
namespace {

TEST(SpecularPower, FollowsPowWithinItsErrorBound) {
  // The error grows with |n log2 x| (the float product's rounding, scaled by ln 2): 2e-7 of
  // the result per unit of it, which where the result can show in a colour (>= 1/255, so
  // |n log2 x| <= 8) is under 2e-6.
  const float exponents[] = {0.5f, 1, 2, 3, 5, 8, 10, 16, 32, 64, 100, 128, 256, 1000, 10000};
  int checked = 0;
  for (const float n : exponents)
    for (int i = 0; i <= 20000; ++i) {
      const float x = float(std::pow(10.0, -6.0 * i / 20000.0));
      const double y = double(n) * std::log2(double(x));
      if (y < -125.0) continue;  // below 2^-126: see the next test
      const double expected = std::pow(double(x), double(n));
      const double got = specular_power(x, n);
      ASSERT_LE(std::fabs(got - expected), 2e-7 * (1.0 + std::fabs(y)) * expected) << x << "^" << n;
      ++checked;
    }
  EXPECT_GT(checked, 100000);
}

TEST(SpecularPower, IsExactWhereTheAnswerIsOne) {
  for (const float x : {1e-6f, 0.25f, 0.5f, 0.9f, 1.0f}) EXPECT_EQ(specular_power(x, 0.0f), 1.0f);
  for (const float n : {0.5f, 1.0f, 7.0f, 1000.0f}) EXPECT_EQ(specular_power(1.0f, n), 1.0f);
}

TEST(SpecularPower, PowersOfTwoAndUnitExponentsComeOutExact) {
  EXPECT_EQ(specular_power(0.5f, 1.0f), 0.5f);
  EXPECT_EQ(specular_power(0.5f, 10.0f), 1.0f / 1024.0f);
  EXPECT_EQ(specular_power(0.25f, 0.5f), 0.5f);
}

TEST(SpecularPower, StaysAtTheSmallestNormalFloatBelowIt) {
  // no underflow into the exponent bits (which would give garbage, not zero)
  const float smallest = 1.17549435e-38f;  // 2^-126
  EXPECT_EQ(specular_power(1e-30f, 100.0f), smallest);
  EXPECT_EQ(specular_power(1e-40f, 100.0f), smallest);  // a denormal cosine
  EXPECT_EQ(specular_power(0.5f, 1e6f), smallest);
}

}  // namespace
}  // namespace rvr
