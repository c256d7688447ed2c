// SPDX-License-Identifier: GPL-3.0-or-later
// A fixture for scripts/check-layers.py (ctest Layers.FixtureWithAnUpwardIncludeFails): model may not
// include io. Not compiled.
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/io/config.hpp"
