// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Test helper: whether the double and the AutoDiff instantiations of a kernel can be bit-identical.
//
// Both round the same operations in the same order on their values, but a compiler that contracts
// a*b + c into one fused multiply-add (GCC's default for C++, -ffp-contract=fast, on an FMA target
// such as -march=native here) decides per instantiation: in the AutoDiff code a product's value is
// also used by the derivative, so it is not fused where the double code's is. The two then differ by
// a few ulp (measured ≤ 4 ε of the wrench's norm). Without contraction (-ffp-contract=off, or a
// target without FMA) they are bit-identical, and the tests require it.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

namespace tiltrotor::test {

/// a*b + c, compiled with this translation unit's contraction setting and never inlined or folded.
[[gnu::noinline]] inline double MultiplyAddProbe(double a, double b, double c) { return a * b + c; }

/// True if this translation unit fuses a*b + c (one rounding): (1 + 2⁻²⁷)² − (1 + 2⁻²⁶) is 2⁻⁵⁴
/// exactly when fused and 0 when the product is rounded first.
inline bool CompilerFusesMultiplyAdd() {
  volatile double a = 1 + 0x1p-27, c = -(1 + 0x1p-26);
  return MultiplyAddProbe(a, a, c) != 0;
}

/// EXPECT that an AutoDiff value equals the double value: bit for bit (signed zeros included)
/// without contraction, else to 8 ε of `scale` (the magnitude of the vector the component is in).
inline void ExpectSameValue(double ad_value, double double_value, double scale, const char* what) {
  static const bool fused = CompilerFusesMultiplyAdd();
  if (fused)
    EXPECT_NEAR(ad_value, double_value, 8 * std::numeric_limits<double>::epsilon() * scale) << what;
  else
    EXPECT_EQ(std::bit_cast<std::uint64_t>(ad_value), std::bit_cast<std::uint64_t>(double_value))
        << what << ": " << ad_value << " vs " << double_value;
}

}  // namespace tiltrotor::test
