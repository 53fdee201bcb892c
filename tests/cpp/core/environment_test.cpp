#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "floatdock/core/environment.hpp"
#include "floatdock/core/errors.hpp"

namespace fc = floatdock::core;

TEST(Environment, DefaultsAreSeaWaterAndStandardGravity) {
  const fc::Environment env;
  EXPECT_DOUBLE_EQ(env.rho, 1025.0);
  EXPECT_DOUBLE_EQ(env.g, 9.80665);
  EXPECT_NO_THROW(env.validate());
  EXPECT_DOUBLE_EQ(env.specific_weight(), 1025.0 * 9.80665);
}

TEST(Environment, RejectsNonPositiveOrNonFiniteValues) {
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    fc::Environment env;
    env.rho = bad;
    try {
      env.validate();
      FAIL() << "accepted rho = " << bad;
    } catch (const floatdock::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("rho"), std::string::npos) << e.what();
    }
  }
  fc::Environment env;
  env.water_depth = -22.0;
  EXPECT_THROW(env.validate(), floatdock::InputError);
}
