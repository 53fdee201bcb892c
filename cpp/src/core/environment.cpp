#include "floatdock/core/environment.hpp"

#include "floatdock/core/errors.hpp"

namespace floatdock::core {

void Environment::validate() const {
  require_positive("environment rho (kg/m³)", rho);
  require_positive("environment g (m/s²)", g);
  require_positive("environment water_depth (m)", water_depth);
}

}  // namespace floatdock::core
