// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The controller types (private to src/control). Each controller lives in one file of this
/// directory and exposes one function returning its ControllerType; registry.cpp lists them.
#include "tiltrotor/control/controller.hpp"

namespace tiltrotor::controllers {

ControllerType PidType();           // pid.cpp
ControllerType NdiType();           // ndi.cpp
ControllerType SmcType();           // smc.cpp
ControllerType LqrType();           // lqr.cpp
ControllerType LqiType();           // lqi.cpp
ControllerType DlqrType();          // dlqr.cpp
ControllerType PlaceType();         // place.cpp
ControllerType LqrScheduledType();  // lqr_scheduled.cpp
ControllerType Px4StyleType();      // px4_style.cpp

}  // namespace tiltrotor::controllers
