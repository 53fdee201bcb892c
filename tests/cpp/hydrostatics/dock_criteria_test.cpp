// Freeboards and rule checks against closed forms: for the upright dock at mark draught T the
// pontoon deck's freeboard is D_p − T; heeled by φ about the centreline mark, a deck point at
// body (x, y, z) is at earth height z cos φ + y sin φ − T cos φ (R_x(φ), mark on the water).
#include <gtest/gtest.h>

#include <cmath>

#include "floatdock/hydrostatics/dock_criteria.hpp"

namespace fh = floatdock::hydrostatics;

namespace {
const fh::DockDecks kFd150{150.0, 40.0, 4.5, 4.0, 16.0};
}

TEST(DockFreeboards, UprightIsDeckHeightMinusDraught) {
  const auto f = fh::dock_freeboards(kFd150, fh::pose_from_draft(75.0, 2.7, 0.0, 0.0));
  EXPECT_NEAR(f.pontoon_centreline, 4.5 - 2.7, 1e-13);
  EXPECT_NEAR(f.pontoon_wing, 4.5 - 2.7, 1e-13);
  EXPECT_NEAR(f.top_deck, 16.0 - 2.7, 1e-13);
}

TEST(DockFreeboards, HeelLowersTheStarboardWing) {
  const double phi = 0.02, T = 3.0;
  const auto f = fh::dock_freeboards(kFd150, fh::pose_from_draft(75.0, T, phi, 0.0));
  auto height = [&](double y, double z) {
    return z * std::cos(phi) + y * std::sin(phi) - T * std::cos(phi);
  };
  EXPECT_NEAR(f.pontoon_centreline, height(0.0, 4.5), 1e-12);
  EXPECT_NEAR(f.pontoon_wing, height(-16.0, 4.5), 1e-12);  // starboard (y < 0) goes down
  EXPECT_NEAR(f.top_deck, height(-20.0, 16.0), 1e-12);
}

TEST(DockCriteria, MarginsAndPassFail) {
  std::vector<fh::DockConditionState> states{
      {fh::DockCondition::kMaximumSubmergence, 1.8, 90.0, fh::pose_from_draft(75, 13.0, 0, 0)},
      {fh::DockCondition::kWorking, 0.9, 400.0, fh::pose_from_draft(75, 4.3, 0, 0)}};
  const auto results = fh::check_dock_criteria(kFd150, states);
  ASSERT_EQ(results.size(), 2u + 1u + 2u + 2u);
  EXPECT_EQ(results[2].name, "freeboard_top_deck");
  EXPECT_NEAR(results[2].margin, (16.0 - 13.0) - 1.0, 1e-12);
  EXPECT_TRUE(results[2].pass);
  EXPECT_EQ(results[3].name, "gm_t");
  EXPECT_FALSE(results[3].pass);  // 0.9 < 1.0
  EXPECT_NEAR(results[3].margin, -0.1, 1e-12);
  EXPECT_EQ(results[5].name, "freeboard_pontoon_cl");
  EXPECT_NEAR(results[5].value, 0.2, 1e-12);
  EXPECT_FALSE(results[5].pass);  // 0.2 m < 0.3 m
  EXPECT_TRUE(results[6].pass);   // 0.2 m ≥ 0.075 m at the wings
}
