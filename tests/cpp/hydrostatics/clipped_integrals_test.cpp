// The clipping kernel against closed forms for a box (exact geometry: round-off tolerances,
// 1e-12 relative), and its analytic derivatives against central finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "floatdock/core/rotation.hpp"
#include "floatdock/geometry/hull_builders.hpp"
#include "floatdock/geometry/hull_sections.hpp"
#include "floatdock/hydrostatics/hull_hydrostatics.hpp"

namespace fg = floatdock::geometry;
namespace fh = floatdock::hydrostatics;

namespace {
constexpr double kL = 150.0, kB = 40.0, kD = 4.5;
const double kRho = 1025.0, kG = 9.80665;

fh::HydrostaticProperties at(const fg::HullSections& s, double draft, double heel, double trim) {
  fh::HullWorkspace ws(s);
  const auto pose = fh::pose_from_draft(s.x_min + 0.5 * s.length, draft, heel, trim);
  fh::evaluate_hull(s, pose, Eigen::VectorXd(), ws);
  return fh::hydrostatic_properties(s, pose, ws, kRho, kG);
}
}  // namespace

TEST(BoxHydrostatics, UprightClosedForm) {
  // V = LBT, KB = T/2, A = LB, BM_T = B²/(12T), BM_L = L²/(12T).
  const auto sections = fg::build_hull_sections(fg::box_hull(kL, kB, kD), {});
  const double T = 2.7;
  const auto h = at(sections, T, 0.0, 0.0);
  EXPECT_NEAR(h.volume, kL * kB * T, 1e-12 * kL * kB * T);
  EXPECT_NEAR(h.kb, T / 2, 1e-12 * T);
  EXPECT_NEAR(h.cob.x(), kL / 2, 1e-12 * kL);
  EXPECT_NEAR(h.waterplane_area, kL * kB, 1e-12 * kL * kB);
  EXPECT_NEAR(h.cof.x(), kL / 2, 1e-12 * kL);
  EXPECT_NEAR(h.bmt, kB * kB / (12 * T), 1e-12 * kB);
  EXPECT_NEAR(h.bml, kL * kL / (12 * T), 1e-12 * kL);
  EXPECT_NEAR(h.draft_aft, T, 1e-12);
  EXPECT_NEAR(h.draft_fwd, T, 1e-12);
  // C33 = ρgA, C44 = ρg(∇ KB + I_T) about the keel origin (buoyancy part).
  EXPECT_NEAR(h.stiffness(2, 2), kRho * kG * kL * kB, 1e-12 * kRho * kG * kL * kB);
  const double c44 = kRho * kG * (kL * kB * T * T / 2 + kL * kB * kB * kB / 12);
  EXPECT_NEAR(h.stiffness(3, 3), c44, 1e-12 * c44);
}

TEST(BoxHydrostatics, HeeledWallSidedClosedForm) {
  // Before the deck edge immerses or the bilge emerges, the box's waterplane at heel φ is a
  // rectangle B/cos φ wide; volume stays LBT for the mark draught T (the mark is on the
  // centreline, the section's centre line), and the centre of buoyancy moves by
  // y_B = −(B² tan φ)/(12 T) along the body's transverse axis, z_B = T/2 + B² tan² φ /(24 T)
  // (the wall-sided formulas, e.g. Biran & López-Pulido 2014, §6.4).
  const auto sections = fg::build_hull_sections(fg::box_hull(kL, kB, kD), {});
  const double T = 2.5, phi = floatdock::core::radians_from_degrees(4.0);
  ASSERT_LT(kB / 2 * std::tan(phi), std::min(T, kD - T));  // wall-sided range
  const auto h = at(sections, T, phi, 0.0);
  EXPECT_NEAR(h.volume, kL * kB * T, 1e-11 * kL * kB * T);
  EXPECT_NEAR(h.cob.y(), -kB * kB * std::tan(phi) / (12 * T), 1e-11 * kB);
  EXPECT_NEAR(h.cob.z(), T / 2 + kB * kB * std::pow(std::tan(phi), 2) / (24 * T), 1e-11 * kD);
  EXPECT_NEAR(h.waterplane_area, kL * kB / std::cos(phi), 1e-11 * kL * kB);
  EXPECT_NEAR(h.i_t, kL * std::pow(kB / std::cos(phi), 3) / 12, 1e-11 * kL * kB * kB * kB);
}

TEST(BoxHydrostatics, TrimmedClosedForm) {
  // Trim θ by the bow: draughts T ∓ (L/2) tan θ at the ends (mark readings along body z).
  const auto sections = fg::build_hull_sections(fg::box_hull(kL, kB, kD), {});
  const double T = 2.5, theta = floatdock::core::radians_from_degrees(0.5);
  const auto h = at(sections, T, 0.0, theta);
  EXPECT_NEAR(h.volume, kL * kB * T, 1e-11 * kL * kB * T);
  EXPECT_NEAR(h.draft_fwd - h.draft_aft, kL * std::tan(theta), 1e-11 * kL);
  EXPECT_NEAR(h.cob.x(), kL / 2 + kL * kL * std::tan(theta) / (12 * T), 1e-10 * kL);
}

TEST(BoxHydrostatics, EmergedAndSubmerged) {
  const auto sections = fg::build_hull_sections(fg::box_hull(10, 4, 2), {});
  const auto out = at(sections, -1.0, 0.0, 0.0);
  EXPECT_EQ(out.volume, 0.0);
  EXPECT_EQ(out.waterplane_area, 0.0);
  const auto deep = at(sections, 7.0, 0.3, 0.2);
  EXPECT_NEAR(deep.volume, 80.0, 1e-12 * 80);
  EXPECT_NEAR(deep.waterplane_area, 0.0, 1e-12);
  EXPECT_LT((deep.cob - Eigen::Vector3d(5, 0, 1)).norm(), 1e-12 * 10);
}

TEST(HullSections, SlabsSumToTheWholeAndCarryTheSectionalLoad) {
  // Slabs of a box at 8 stations: volumes L_k B T each, centred in their interval.
  const auto hull = fg::box_hull(kL, kB, kD);
  std::vector<double> stations;
  for (int k = 1; k < 8; ++k) stations.push_back(18.75 * k);
  const auto sections = fg::build_hull_sections(hull, stations);
  ASSERT_EQ(sections.slabs.size(), 8u);
  const double T = 3.0;
  const auto h = at(sections, T, 0.0, 0.0);
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_NEAR(h.slab_volume[k], 18.75 * kB * T, 1e-11 * kL * kB * T);
    EXPECT_NEAR(h.slab_lcb[k], 18.75 * (k + 0.5), 1e-10 * kL);
  }
  EXPECT_NEAR(h.volume, kL * kB * T, 1e-11 * kL * kB * T);
}

TEST(HullSections, DeflectionOffsetsMoveTheSlabs) {
  // A uniform offset w raises the whole hull: the volume is LB(T − w).
  const auto sections = fg::build_hull_sections(fg::box_hull(kL, kB, kD), {50.0, 100.0});
  fh::HullWorkspace ws(sections);
  const auto pose = fh::pose_from_draft(75.0, 3.0, 0.0, 0.0);
  Eigen::VectorXd w = Eigen::VectorXd::Constant(sections.stations.size(), 0.1);
  fh::evaluate_hull(sections, pose, w, ws);
  EXPECT_NEAR(ws.total.volume, kL * kB * 2.9, 1e-10 * kL * kB);
  // A hogging deflection (ends down 0.1 m, middle stations 0): linear in each slab.
  w << 0.0, 0.1, 0.1, 0.0;
  fh::evaluate_hull(sections, pose, w, ws);
  const double expected = kL * kB * 3.0 - kB * (0.5 * 50 * 0.1 + 50 * 0.1 + 0.5 * 50 * 0.1);
  EXPECT_NEAR(ws.total.volume, expected, 1e-10 * kL * kB);
}

TEST(BuoyancyStiffness, MatchesFiniteDifferences) {
  // −∂(F_z, M_x, M_y)/∂(heave, roll, pitch) by central differences of the exact integrals
  // (h = 1e-6: truncation ~ h² · |∂³|, well below 1e-6 relative).
  const auto sections =
      fg::build_hull_sections(fg::box_hull(150, 40, 8.0), {40.0, 90.0});
  const double rg = kRho * kG;
  for (const auto& [draft, heel, trim] :
       {std::tuple{3.0, 0.05, 0.01}, std::tuple{7.0, -0.1, 0.02}, std::tuple{4.4, 0.02, -0.01}}) {
    const auto base = fh::pose_from_draft(75, draft, heel, trim);
    fh::HullWorkspace ws(sections);
    auto wrench = [&](const Eigen::Vector3d& dt, const Eigen::Vector3d& omega) {
      // Move the body: translate by dt and rotate by omega (small, E axes) about its origin.
      fh::FloatingPose p = base;
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(omega.norm(), omega.norm() > 0 ? omega.normalized()
                                                           : Eigen::Vector3d::UnitX())
              .toRotationMatrix() *
          fh::rotation_of(base);
      // Evaluate with the general rotation: transform the slab vertices by hand.
      ws.total.reset();
      for (std::size_t k = 0; k < sections.slabs.size(); ++k) {
        fg::VertexArray V = sections.slabs[k].vertices * R.transpose();
        V.rowwise() += (Eigen::Vector3d(0, 0, p.z_origin) + dt).transpose();
        fh::ClippedIntegrals s;
        fh::accumulate_below_plane(V, sections.slabs[k].triangles, 0.0, s);
        ws.total += s;
      }
      const Eigen::Vector3d origin = Eigen::Vector3d(0, 0, p.z_origin) + dt;
      const auto& s = ws.total;
      // Moments of the buoyancy about the moved origin.
      return Eigen::Vector3d(rg * s.volume, rg * (s.first_moment.y() - s.volume * origin.y()),
                             -rg * (s.first_moment.x() - s.volume * origin.x()));
    };
    fh::evaluate_hull(sections, base, Eigen::VectorXd(), ws);
    const auto props = fh::hydrostatic_properties(sections, base, ws, kRho, kG);
    const double h = 1e-6;
    for (int j = 0; j < 6; ++j) {
      Eigen::Vector3d dt = Eigen::Vector3d::Zero(), om = Eigen::Vector3d::Zero();
      Eigen::Vector3d dt2 = dt, om2 = om;
      (j < 3 ? dt(j) : om(j - 3)) = h;
      (j < 3 ? dt2(j) : om2(j - 3)) = -h;
      const Eigen::Vector3d fd = -(wrench(dt, om) - wrench(dt2, om2)) / (2 * h);
      const double scale = props.stiffness.cwiseAbs().maxCoeff();
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(props.stiffness(2 + i, j), fd(i), 1e-6 * scale)
            << "draft " << draft << " row " << 2 + i << " col " << j;
      }
    }
  }
}

TEST(HullSections, CutsAGeneralMeshIntoClosedSlabs) {
  // A Wigley hull (curved, 3274 triangles) cut at stations that fall between its grid lines:
  // every slab is closed (build_hull_sections validates each), and the slabs' volumes and first
  // moments add up to the hull's (divergence theorem on the same surface plus cancelling caps,
  // so round-off only: 1e-12 relative).
  const auto hull = fg::wigley_hull(100.0, 10.0, 6.0, 10.0);
  const auto sections = fg::build_hull_sections(hull, {7.3, 21.1, 50.0, 64.9, 88.8});
  ASSERT_EQ(sections.slabs.size(), 6u);
  double volume = 0.0, moment_x = 0.0;
  for (const auto& slab : sections.slabs) {
    const auto integrals = fg::mesh_integrals(slab);
    volume += integrals.volume;
    moment_x += integrals.volume * integrals.centroid.x();
  }
  EXPECT_NEAR(volume, hull.volume(), 1e-12 * hull.volume());
  EXPECT_NEAR(moment_x, hull.volume() * hull.centroid().x(), 1e-12 * hull.volume() * 100.0);
}

TEST(HullSections, UDockSlabsCarryTheirShareOfTheSection) {
  // FD150's U-section prism cut at the pontoon tank bulkheads (no vertices there before the
  // cut): each slab's volume is the section area × its length, exactly.
  const auto hull = fg::u_dock_hull(150.0, 40.0, 4.5, 4.0, 16.0);
  std::vector<double> stations;
  for (int k = 1; k < 8; ++k) stations.push_back(18.75 * k);
  const auto sections = fg::build_hull_sections(hull, stations);
  const double area = 40.0 * 4.5 + 2 * 4.0 * (16.0 - 4.5);
  for (std::size_t k = 0; k < sections.slabs.size(); ++k) {
    const auto& slab = sections.slabs[k];
    EXPECT_NEAR(fg::mesh_integrals(slab).volume, area * 18.75, 1e-11 * area * 150.0);
    // Interior slabs are cut alike (pieces of the same long triangles and two minimal caps):
    // the count does not grow along the hull.
    if (k > 0 && k + 1 < sections.slabs.size()) {
      EXPECT_EQ(slab.triangles.rows(), sections.slabs[1].triangles.rows());
    }
    EXPECT_LE(slab.triangles.rows(), 80);
  }
}

TEST(HullSections, KnucklesOfASteppedDeck) {
  // A prism of L-shaped profile (x, z): deck at z = 2 aft of x = 5 and z = 3 forward of it,
  // extruded over y ∈ [−1, 1]. Its only transverse knuckles inside the ends are the two edges of
  // the step at x = 5 (right angles); the ends x = 0 and x = 10 are excluded by definition.
  const double profile[6][2] = {{0, 0}, {10, 0}, {10, 3}, {5, 3}, {5, 2}, {0, 2}};
  fg::TriangleMesh mesh;
  mesh.vertices.resize(12, 3);
  for (int i = 0; i < 6; ++i) {
    mesh.vertices.row(i) << profile[i][0], -1.0, profile[i][1];     // starboard side
    mesh.vertices.row(6 + i) << profile[i][0], 1.0, profile[i][1];  // port side
  }
  std::vector<std::array<int, 3>> t;
  // The profile runs counter-clockwise seen from −y (starboard), so starboard faces keep it.
  for (auto tri : {std::array<int, 3>{0, 1, 4}, {0, 4, 5}, {1, 2, 3}, {1, 3, 4}}) {
    t.push_back(tri);
    t.push_back({6 + tri[0], 6 + tri[2], 6 + tri[1]});
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    t.push_back({i, 6 + i, 6 + j});
    t.push_back({i, 6 + j, j});
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(t.size()), 3);
  for (std::size_t k = 0; k < t.size(); ++k) {
    mesh.triangles.row(static_cast<Eigen::Index>(k)) << t[k][0], t[k][1], t[k][2];
  }
  const fg::Hull hull(mesh, "stepped deck");
  EXPECT_NEAR(hull.volume(), 2.0 * (10 * 2 + 5 * 1), 1e-12);
  const auto knuckles = fg::knuckle_stations(hull, floatdock::core::radians_from_degrees(10.0));
  ASSERT_EQ(knuckles.size(), 1u);
  EXPECT_NEAR(knuckles[0], 5.0, 1e-12);
  // A box has none inside its ends.
  EXPECT_TRUE(fg::knuckle_stations(fg::box_hull(10, 2, 2), 0.1).empty());
}

TEST(HullSections, StationOnATransverseFace) {
  // An L-profile prism (deck at z = 10 aft of x = 50, z = 5 forward of it) cut at its own knuckle
  // x = 50, where the step face lies in the station plane: the face belongs to the aft slab it
  // bounds, both slabs are closed, and their volumes are the closed forms 50·20·10, 50·20·5.
  const double profile[6][2] = {{0, 0}, {100, 0}, {100, 5}, {50, 5}, {50, 10}, {0, 10}};
  fg::TriangleMesh mesh;
  mesh.vertices.resize(12, 3);
  for (int i = 0; i < 6; ++i) {
    mesh.vertices.row(i) << profile[i][0], -10.0, profile[i][1];
    mesh.vertices.row(6 + i) << profile[i][0], 10.0, profile[i][1];
  }
  std::vector<std::array<int, 3>> t;
  for (auto tri : {std::array<int, 3>{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}}) {
    t.push_back(tri);
    t.push_back({6 + tri[0], 6 + tri[2], 6 + tri[1]});
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    t.push_back({i, 6 + i, 6 + j});
    t.push_back({i, 6 + j, j});
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(t.size()), 3);
  for (std::size_t k = 0; k < t.size(); ++k) {
    mesh.triangles.row(static_cast<Eigen::Index>(k)) << t[k][0], t[k][1], t[k][2];
  }
  const fg::Hull hull(mesh, "L prism");
  for (const auto& stations : {std::vector<double>{50.0}, std::vector<double>{25.0, 50.0, 75.0}}) {
    const auto sections = fg::build_hull_sections(hull, stations);
    double total = 0.0;
    for (std::size_t k = 0; k < sections.slabs.size(); ++k) {
      const double v = fg::mesh_integrals(sections.slabs[k]).volume;
      const double x_mid = 0.5 * (sections.stations[k] + sections.stations[k + 1]);
      const double expected =
          (sections.stations[k + 1] - sections.stations[k]) * 20.0 * (x_mid < 50 ? 10.0 : 5.0);
      EXPECT_NEAR(v, expected, 1e-9 * expected);
      total += v;
    }
    EXPECT_NEAR(total, hull.volume(), 1e-12 * hull.volume());
    const auto h = at(sections, 7.0, 0.0, 0.0);  // the step is above water aft, dry forward
    EXPECT_NEAR(h.volume, 50 * 20 * 7.0 + 50 * 20 * 5.0, 1e-9 * h.volume);
  }
}
