// SPDX-License-Identifier: GPL-3.0-or-later
// Hover trim of the installed TT-1 vehicle; prints the residual and exits 0 if it is an equilibrium.
#include <iostream>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const tiltrotor::Model<double> model(tiltrotor::LoadVehicle(argv[1]), {});
  const tiltrotor::HoverTrim trim = tiltrotor::SolveHoverTrim(model);
  std::cout << "residual " << trim.residual << " omega_b " << trim.u[2] << "\n";
  return trim.residual < 1e-9 ? 0 : 1;
}
