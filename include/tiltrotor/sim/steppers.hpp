// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The simulator's RK4 stepper on its integrator state (Boost.Odeint), for simulator.cpp and the
/// benchmarks that time one bare plant step.
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

#include "tiltrotor/sim/integrator_rhs.hpp"

namespace tiltrotor {

/// Classic fourth-order Runge–Kutta on IntegratorState (four RHS evaluations per step).
using Rk4Stepper = boost::numeric::odeint::runge_kutta4<IntegratorState, double, IntegratorState, double,
                                                        boost::numeric::odeint::vector_space_algebra>;

}  // namespace tiltrotor
