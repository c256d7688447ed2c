// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the binding files of the tiltrotor Python module share (tiltrotor_module.cpp: the module,
// model, simulation and analysis; control_binding.cpp: controllers, references and LQR).
#include <pybind11/pybind11.h>

#include <fmt/format.h>

#include <string>

#include "tiltrotor/control/reference.hpp"
#include "tiltrotor/math/types.hpp"

namespace tiltrotor::python {

/// os.fspath(o) as a string: a str or any path-like object.
inline std::string PathString(const pybind11::handle& o) {
  return pybind11::str(pybind11::module_::import("os").attr("fspath")(o));
}

/// A 12-state from numpy (ValueError naming `what` and the states otherwise).
inline Vector12<double> Vec12(const Eigen::VectorXd& v, const char* what) {
  if (v.size() != 12)
    throw pybind11::value_error(
        fmt::format("{} must have 12 elements [x y z u v w phi theta psi p q r], got {}", what, v.size()));
  return v;
}

/// A reference sample as Python sees it: {position, velocity, acceleration, jerk, yaw, yaw_rate, phase}.
pybind11::dict ReferenceDict(const ReferenceSample& r);

/// Controller, lqr, dlqr (control_binding.cpp).
void BindControl(pybind11::module_& m);

}  // namespace tiltrotor::python
