// Ropes and fenders between dock and vessel (floatdock/mooring/dock_vessel_links.hpp) against
// Hooke's law, Newton's third law (the two wrenches cancel about any common point) and the
// fender's linear law. (Its allocation count is in mooring_line_set_test.cpp, the one
// translation unit of this executable that interposes malloc.)
#include "floatdock/mooring/dock_vessel_links.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "floatdock/core/errors.hpp"

namespace fm = floatdock::mooring;
namespace fc = floatdock::core;
using floatdock::InputError;

namespace {

// RV115's port stern line (data/vessels/rv115.toml), docked at dock (20, 0, 6.1).
const Eigen::Vector3d kVesselPoint(20.0, 10.34, 10.0), kDockPoint(25.0, 17.0, 16.0);
constexpr double kEA = 2.0e7, kPretension = 5.0e4;

fc::Pose at(const Eigen::Vector3d& p) {
  fc::Pose X;
  X.p_AB_A = p;
  return X;
}

fm::DockVesselLinks links(double winch = 0.0) {
  const fc::Pose X_DS = at({20.0, 0.0, 6.1});
  std::vector<fm::Rope> ropes{fm::rope_from_pretension("stern", kVesselPoint, kDockPoint, kEA,
                                                       kPretension, X_DS, winch)};
  fm::Fender f;
  f.name = "port_fender_1";
  f.p_DF_D = {45.0, 16.0, 12.0};
  f.n_D = {0.0, -1.0, 0.0};
  f.thickness = 1.0;
  f.stiffness = 1.0e6;
  f.p_SQ_S = {25.0, 11.0, 5.9};  // vessel side plane y = 11 (vessel frame)
  f.m_S = {0.0, 1.0, 0.0};
  return fm::build_dock_vessel_links(std::move(ropes), {f});
}

Eigen::Vector3d torque_about_origin(const fc::Wrench& F, const Eigen::Vector3d& p_origin) {
  return F.torque + p_origin.cross(F.force);
}

}  // namespace

TEST(DockVesselLinks, PretensionAtTheReferencePoseAndHooke) {
  const auto model = links();
  fm::DockVesselLinksWorkspace ws(model);
  const fc::Pose X_WD = at({0.0, 0.0, -2.7}), X_WS = at({20.0, 0.0, 3.4});
  fm::evaluate_dock_vessel_links(model, ws, X_WD, X_WS);
  EXPECT_NEAR(ws.rope_tension[0], kPretension, 1e-9 * kPretension);
  // The vessel moves 0.1 m to starboard: the rope (toward +y and aft) stretches.
  const fc::Pose moved = at({20.0, -0.1, 3.4});
  const auto loads = fm::evaluate_dock_vessel_links(model, ws, X_WD, moved);
  const double d0 = (kDockPoint - (kVesselPoint + Eigen::Vector3d(20.0, 0.0, 6.1))).norm();
  const double d = (kDockPoint - (kVesselPoint + Eigen::Vector3d(20.0, -0.1, 6.1))).norm();
  const double L0 = d0 / (1.0 + kPretension / kEA);
  EXPECT_NEAR(ws.rope_tension[0], kEA * (d / L0 - 1.0), 1e-6);
  // Newton's third law: equal and opposite forces, torques cancelling about W's origin.
  EXPECT_LT((loads.F_Do_W.force + loads.F_So_W.force).norm(), 1e-9);
  const Eigen::Vector3d total = torque_about_origin(loads.F_Do_W, X_WD.p_AB_A) +
                                torque_about_origin(loads.F_So_W, moved.p_AB_A);
  EXPECT_LT(total.norm(), 1e-6);
  // The rope pulls the vessel toward the dock point (+y).
  EXPECT_GT(loads.F_So_W.force.y(), 0.0);
}

TEST(DockVesselLinks, TensionOnlyAndWinch) {
  const fc::Pose X_WD = at({0.0, 0.0, -2.7});
  const fc::Pose closer = at({20.0, 1.0, 3.4});  // 1 m toward the port wall: slack
  {
    const auto model = links();
    fm::DockVesselLinksWorkspace ws(model);
    const auto loads = fm::evaluate_dock_vessel_links(model, ws, X_WD, closer);
    EXPECT_EQ(ws.rope_tension[0], 0.0);
    EXPECT_EQ(loads.F_So_W.force.norm(), 0.0);
  }
  {
    const auto model = links(3.0e4);  // constant-tension winch
    fm::DockVesselLinksWorkspace ws(model);
    fm::evaluate_dock_vessel_links(model, ws, X_WD, closer);
    EXPECT_EQ(ws.rope_tension[0], 3.0e4);
    fm::evaluate_dock_vessel_links(model, ws, X_WD, at({20.0, -2.0, 3.4}));
    EXPECT_EQ(ws.rope_tension[0], 3.0e4);
  }
}

TEST(DockVesselLinks, FenderIsCompressionOnlyAndLinear) {
  const auto model = links();
  fm::DockVesselLinksWorkspace ws(model);
  const fc::Pose X_WD = at({0.0, 0.0, -2.7});
  // Docked: vessel side at y = 11, fender face at 16 − 1 = 15: a 4 m gap, no force.
  fm::evaluate_dock_vessel_links(model, ws, X_WD, at({20.0, 0.0, 3.4}));
  EXPECT_EQ(ws.fender_force[0], 0.0);
  // Vessel 4.3 m to port: side at y = 15.3, compression 0.3 m, force k·0.3 to starboard.
  const fc::Pose X_WS = at({20.0, 4.3, 3.4});
  const auto loads = fm::evaluate_dock_vessel_links(model, ws, X_WD, X_WS);
  EXPECT_NEAR(ws.fender_compression[0], 0.3, 1e-12);
  EXPECT_NEAR(ws.fender_force[0], 3.0e5, 1e-6);
  // The rope (slack now) adds nothing; the fender pushes the vessel to −y and the dock to +y.
  EXPECT_NEAR(loads.F_So_W.force.y(), -3.0e5, 1e-6);
  EXPECT_NEAR(loads.F_Do_W.force.y(), 3.0e5, 1e-6);
  const Eigen::Vector3d total = torque_about_origin(loads.F_Do_W, X_WD.p_AB_A) +
                                torque_about_origin(loads.F_So_W, X_WS.p_AB_A);
  EXPECT_LT(total.norm(), 1e-6);
}

TEST(DockVesselLinks, BadInputThrows) {
  EXPECT_THROW(fm::rope_from_pretension("r", kVesselPoint, kDockPoint, -1.0, 1.0, at({20, 0, 6.1})),
               InputError);
  EXPECT_THROW(fm::rope_from_pretension("r", kVesselPoint, kDockPoint, kEA, -1.0, at({20, 0, 6.1})),
               InputError);
  fm::Fender f;
  f.name = "f";
  f.thickness = 1.0;
  f.stiffness = 1.0;
  f.n_D = Eigen::Vector3d::Zero();
  EXPECT_THROW(fm::build_dock_vessel_links({}, {f}), InputError);
}
