// SPDX-License-Identifier: GPL-3.0-or-later
// The controller registry: one entry per controller file in src/control/controllers/.
#include "controllers/controllers.hpp"

namespace tiltrotor {

const std::vector<ControllerType>& ControllerTypes() {
  static const std::vector<ControllerType> types{
      controllers::PidType(),   controllers::LqrType(),          controllers::LqiType(),
      controllers::DlqrType(),  controllers::PlaceType(),        controllers::LqrScheduledType(),
      controllers::NdiType(),   controllers::SmcType(),          controllers::Px4StyleType(),
  };
  return types;
}

}  // namespace tiltrotor
