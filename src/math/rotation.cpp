// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/math/rotation.hpp"

#include <numbers>

namespace tiltrotor {

Vector4<double> QuaternionFromEuler(double phi, double theta, double psi) {
  const double cf = std::cos(phi / 2), sf = std::sin(phi / 2);
  const double ct = std::cos(theta / 2), st = std::sin(theta / 2);
  const double cp = std::cos(psi / 2), sp = std::sin(psi / 2);
  Vector4<double> q;
  q << cp * ct * cf + sp * st * sf, cp * ct * sf - sp * st * cf, cp * st * cf + sp * ct * sf,
      sp * ct * cf - cp * st * sf;
  return q;
}

Vector3<double> EulerFromRotation(const Matrix3<double>& R) {
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  // atan2 returns [−π, π] (−π for a −0.0 numerator): map −π to π, so both angles lie in (−π, π].
  const auto half_open = [](double a) { return a <= -std::numbers::pi ? std::numbers::pi : a; };
  return {half_open(std::atan2(R(2, 1), R(2, 2))), std::asin(s), half_open(std::atan2(R(1, 0), R(0, 0)))};
}

double WrapAngle(double a) {
  constexpr double pi = std::numbers::pi;
  double w = std::remainder(a, 2 * pi);
  if (w <= -pi) w += 2 * pi;
  return w;
}

}  // namespace tiltrotor
