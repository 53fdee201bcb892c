#include "floatdock/core/errors.hpp"

#include <cmath>
#include <cstdio>

namespace floatdock {

std::string format_number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.10g", value);
  return buffer;
}

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value)) {
    throw InputError(field + ": " + format_number(value) +
                     " is not finite; expected a finite number");
  }
}

void require_positive(const std::string& field, double value) {
  require_finite(field, value);
  if (!(value > 0.0)) {
    throw InputError(field + ": " + format_number(value) + " must be > 0");
  }
}

}  // namespace floatdock
