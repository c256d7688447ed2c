// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/linearize.hpp"

namespace tiltrotor {

Linearization Linearize(const Model<AutoDiff17>& model, const Vector12<double>& x0, const Vector5<double>& u0,
                        const Eigen::Vector3d& wind_N) {
  using D = AutoDiff17::DerType;
  Vector12<AutoDiff17> x;
  Vector5<AutoDiff17> u;
  for (int i = 0; i < 12; ++i) x[i] = AutoDiff17(x0[i], D::Unit(i));
  for (int i = 0; i < 5; ++i) u[i] = AutoDiff17(u0[i], D::Unit(12 + i));
  const Vector5<AutoDiff17> ud = Vector5<AutoDiff17>::Constant(AutoDiff17(0.0, D::Zero()));
  const Vector3<AutoDiff17> w = wind_N.cast<AutoDiff17>();
  const Vector12<AutoDiff17> f = model.EulerDerivative(x, u, ud, w);
  Linearization lin;
  for (int r = 0; r < 12; ++r) {
    lin.f0[r] = f[r].value();
    lin.A.row(r) = f[r].derivatives().head<12>().transpose();
    lin.B.row(r) = f[r].derivatives().tail<5>().transpose();
  }
  return lin;
}

}  // namespace tiltrotor
