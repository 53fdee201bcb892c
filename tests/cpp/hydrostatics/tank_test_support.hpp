#pragma once
// Shared by the ballast tanks' tests (tank_*_test.cpp): FD150's pontoon tank P2P, a hopper tank,
// the FD150 U-section hull and its 32 tanks, and an independent clipping of a tank's geometry.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/geometry/hull.hpp"
#include "floatdock/geometry/hull_builders.hpp"
#include "floatdock/geometry/hull_sections.hpp"
#include "floatdock/hydrostatics/hull_hydrostatics.hpp"
#include "floatdock/hydrostatics/tank.hpp"

namespace tank_test {

namespace fg = floatdock::geometry;
namespace fh = floatdock::hydrostatics;
using floatdock::InputError;
using floatdock::core::radians_from_degrees;

// FD150 pontoon tank P2P (docs/reference_dock.md): x ∈ [18.75, 37.5], y ∈ [7, 20], z ∈ [0, 4.5].
constexpr double kX0 = 18.75, kX1 = 37.5, kY0 = 7.0, kY1 = 20.0, kZ0 = 0.0, kZ1 = 4.5;
constexpr double kLen = kX1 - kX0, kBreadth = kY1 - kY0, kHeight = kZ1 - kZ0;
constexpr double kMu = 0.97, kRhoTank = 1025.0;

inline void report(const std::string& what, double measured) {
  std::printf("[ measured ] %-64s %.3e\n", what.c_str(), measured);
}

inline fh::Tank p2p() { return fh::box_tank("P2P", kX0, kX1, kY0, kY1, kZ0, kZ1, kMu); }

inline fh::TankState evaluate(const fh::Tank& tank, const fh::FloatingPose& pose, double volume) {
  fh::TankWorkspace workspace(tank);
  fh::TankState state;
  fh::evaluate_tank(tank, pose, volume, workspace, state);
  return state;
}

// An independent clipping of the tank's geometry below the E plane z = level: the body vertices
// mapped to E directly and the kernel called once, outside the level solve. With
// `shift_xy`, E's x and y are taken from that horizontal point (the sums' x, y moments are then
// about it): this keeps the round-off of a far-forward tank with a drop of water in it below
// the level solve's own tolerance.
inline fh::ClippedIntegrals clip_at(const fh::Tank& tank, const fh::FloatingPose& pose,
                                    double level,
                                    const Eigen::Vector2d& shift_xy = Eigen::Vector2d::Zero()) {
  const Eigen::Matrix3d R = fh::rotation_of(pose);
  fg::VertexArray vertices = tank.mesh().vertices * R.transpose();
  vertices.col(0).array() -= shift_xy.x();
  vertices.col(1).array() -= shift_xy.y();
  vertices.col(2).array() += pose.z_origin;
  fh::ClippedIntegrals sums;
  fh::accumulate_below_plane(vertices, tank.mesh().triangles, level, sums);
  return sums;
}

// E z of a body point at `pose` (p_E = R_y(trim) R_x(heel) p_B + (0, 0, z_origin)).
inline double earth_z(const fh::FloatingPose& pose, const Eigen::Vector3d& p_B) {
  return pose.z_origin + (fh::rotation_of(pose) * p_B).z();
}

// A prism along x over a (y, z) polygon given counter-clockwise, with a triangulation of it
// (counter-clockwise triples of polygon indices): closed and outward.
inline fg::TriangleMesh prism_mesh(const std::vector<Eigen::Vector2d>& polygon,
                                   const std::vector<std::array<int, 3>>& cap, double x0,
                                   double x1) {
  const int n = static_cast<int>(polygon.size());
  fg::TriangleMesh mesh;
  mesh.vertices.resize(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    mesh.vertices.row(i) << x0, polygon[i].x(), polygon[i].y();
    mesh.vertices.row(n + i) << x1, polygon[i].x(), polygon[i].y();
  }
  mesh.triangles.resize(2 * static_cast<Eigen::Index>(cap.size()) + 2 * n, 3);
  Eigen::Index t = 0;
  for (const auto& c : cap) {
    mesh.triangles.row(t++) << n + c[0], n + c[1], n + c[2];  // x = x1, normal +x
    mesh.triangles.row(t++) << c[0], c[2], c[1];              // x = x0, normal −x
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.row(t++) << i, j, n + j;
    mesh.triangles.row(t++) << i, n + j, n + i;
  }
  return mesh;
}

// A hopper (bilge) tank: hexagonal section, bottom 8 m wide widening to 12 m at z = 3, vertical
// sides up to z = 5, x ∈ [131.25, 150] (far forward, to exercise the centring).
constexpr double kHopperX0 = 131.25, kHopperX1 = 150.0;
inline fh::Tank hopper_tank(double permeability = 0.95) {
  const std::vector<Eigen::Vector2d> section = {{-4, 0}, {4, 0}, {6, 3}, {6, 5}, {-6, 5}, {-6, 3}};
  return fh::Tank("H1",
                  prism_mesh(section, {{{0, 1, 2}}, {{0, 2, 3}}, {{0, 3, 4}}, {{0, 4, 5}}},
                             kHopperX0, kHopperX1),
                  permeability);
}

// Volume of the hopper's geometry below body z (upright): width w(z) = 8 + 4z/3 up to z = 3,
// then 12; V = L ∫ w dz.
inline double hopper_geometric_volume(double z) {
  const double L = kHopperX1 - kHopperX0;
  if (z <= 3.0) return L * (8.0 * z + 2.0 * z * z / 3.0);
  return L * (30.0 + 12.0 * (z - 3.0));
}

// The FD150 U-section hull (docs/reference_dock.md: 150 × 40 m, pontoon 4.5 m, walls 4 m wide up to
// z = 16), as a prism of the 10-corner section with a hand triangulation.
inline fg::Hull fd150_hull() {
  const std::vector<Eigen::Vector2d> section = {{-20, 0},  {20, 0},   {20, 4.5},  {20, 16},
                                                {16, 16},  {16, 4.5}, {-16, 4.5}, {-16, 16},
                                                {-20, 16}, {-20, 4.5}};
  const std::vector<std::array<int, 3>> cap = {{{0, 1, 2}}, {{0, 2, 5}}, {{0, 5, 6}}, {{0, 6, 9}},
                                               {{5, 2, 3}}, {{5, 3, 4}}, {{9, 6, 7}}, {{9, 7, 8}}};
  return fg::Hull(prism_mesh(section, cap, 0.0, 150.0), "FD150 test hull");
}

// The 32 ballast tanks of FD150 (docs/reference_dock.md).
inline fh::TankSet fd150_tanks() {
  std::vector<fh::Tank> tanks;
  for (int k = 0; k < 8; ++k) {
    const double x0 = 18.75 * k, x1 = x0 + 18.75;
    const std::string n = std::to_string(k + 1);
    tanks.push_back(fh::box_tank("P" + n + "P", x0, x1, 7, 20, 0, 4.5, 0.97));
    tanks.push_back(fh::box_tank("P" + n + "C", x0, x1, -7, 7, 0, 4.5, 0.97));
    tanks.push_back(fh::box_tank("P" + n + "S", x0, x1, -20, -7, 0, 4.5, 0.97));
  }
  for (int k = 0; k < 4; ++k) {
    const double x0 = 37.5 * k, x1 = x0 + 37.5;
    const std::string n = std::to_string(k + 1);
    tanks.push_back(fh::box_tank("WP" + n, x0, x1, 16, 20, 4.5, 10.5, 0.95));
    tanks.push_back(fh::box_tank("WS" + n, x0, x1, -20, -16, 4.5, 10.5, 0.95));
  }
  return fh::TankSet(std::move(tanks));
}

inline double relative(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

}  // namespace tank_test
