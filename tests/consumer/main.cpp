// SPDX-License-Identifier: GPL-3.0-or-later
// README's C++ snippet, built against the installed package (run.cmake checks that README shows this
// file's code): the hover trim of the installed TT-1; exits 0 if it is an equilibrium.
#include <iostream>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"

int main() {
  // TILTROTOR_CONFIG_DIR: the installed configs/ (the CMake package's tiltrotor_CONFIG_DIR)
  const tiltrotor::Model<double> model(tiltrotor::LoadVehicle(TILTROTOR_CONFIG_DIR "/vehicles/tt1.yaml"), {});
  const tiltrotor::HoverTrim trim = tiltrotor::SolveHoverTrim(model);  // trim.u, trim.residual
  std::cout << "residual " << trim.residual << " omega_b " << trim.u[2] << "\n";
  return trim.residual < 1e-9 ? 0 : 1;
}
