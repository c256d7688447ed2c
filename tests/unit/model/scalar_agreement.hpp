// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Test helper: how closely the double and the AutoDiff instantiations of a kernel agree.
//
// Both round the same operations in the same order on their values, but the compiler decides per
// instantiation: with contraction (GCC's default for C++, -ffp-contract=fast, on an FMA target such as
// -march=native here) a product whose value the AutoDiff code also uses for the derivative is not fused
// where the double code's is, and at other optimisation levels (-O1, the sanitizer build) the two round
// differently in other places too (1–70 ulp of small components, measured). The values then agree to
// a few ε of the magnitude of the vector they are part of (measured ≤ 4 ε of the wrench's norm), which
// the tests require; bit-identity is not something the language promises across instantiations.
#include <gtest/gtest.h>

#include <limits>

namespace tiltrotor::test {

/// EXPECT that an AutoDiff value equals the double value to 8 ε of `scale` (the magnitude of the
/// vector the component is in).
inline void ExpectSameValue(double ad_value, double double_value, double scale, const char* what) {
  EXPECT_NEAR(ad_value, double_value, 8 * std::numeric_limits<double>::epsilon() * scale) << what;
}

}  // namespace tiltrotor::test
