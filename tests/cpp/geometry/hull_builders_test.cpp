// The parametric hull builders (u_dock_hull, wigley_hull, offsets_hull) against closed forms.
// Flat-faced solids (the U-dock prism, boxes, wedges and other tables that are linear on each
// cell) are integrated exactly by the mesh, so their tolerance is round-off: 1e-12 relative.
// Curved forms (Wigley) converge at second order: their tests assert the observed order.
#include "floatdock/geometry/hull_builders.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace fg = floatdock::geometry;

namespace {

// Expects `build` to throw InputError whose message contains every one of `needles`.
void expect_input_error(const std::function<void()>& build,
                        const std::vector<std::string>& needles) {
  try {
    build();
    ADD_FAILURE() << "no error; expected one containing '" << needles.front() << "'";
  } catch (const floatdock::InputError& e) {
    const std::string message = e.what();
    for (const auto& needle : needles) {
      EXPECT_NE(message.find(needle), std::string::npos) << "'" << needle << "' in: " << message;
    }
  }
}

// The Wigley half-breadth (Wigley 1934; the formula of the header), for sampling tables.
double wigley_half_breadth(double x, double z, double L, double B, double T) {
  const double xi = (2 * x - L) / L;
  const double zeta = z <= T ? (T - z) / T : 0.0;
  return B / 2 * (1 - xi * xi) * (1 - zeta * zeta);
}

std::vector<double> linspace(double a, double b, int intervals) {
  std::vector<double> v(intervals + 1);
  for (int k = 0; k <= intervals; ++k) v[k] = a + (b - a) * k / intervals;
  v.back() = b;
  return v;
}

// Wigley closed forms (integrals of the header's formula): V = 4/9 LBT + 2/3 LB (D − T); the
// part below T has its centroid at 5T/8 and the wall-sided part at (T + D)/2.
double wigley_volume(double L, double B, double T, double D) {
  return 4.0 / 9.0 * L * B * T + 2.0 / 3.0 * L * B * (D - T);
}
double wigley_centroid_z(double L, double B, double T, double D) {
  const double below = 4.0 / 9.0 * L * B * T, above = 2.0 / 3.0 * L * B * (D - T);
  return (below * 5.0 * T / 8.0 + above * (T + D) / 2.0) / (below + above);
}

bool has_vertex(const fg::Hull& hull, double x, double y, double z) {
  const auto& v = hull.mesh().vertices;
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    if (v(i, 0) == x && v(i, 1) == y && v(i, 2) == z) return true;
  }
  return false;
}

}  // namespace

// ------------------------------------------------------------------------------------- U-dock

// FD150 (docs/reference_dock.md): L 150, B 40, pontoon 4.5, walls 4 m wide to z = 16. Closed forms
// of the prism: V = L (B D_p + 2 w (top − D_p)); area = L × perimeter + 2 × section area, perimeter
// 2B + 4 top − 2 D_p; centroid at L/2 on the centreline, z from the section's first moment.
// Flat faces: exact up to round-off, 1e-12 relative.
TEST(UDockHull, ReferenceDockClosedForms) {
  const double L = 150, B = 40, Dp = 4.5, w = 4, top = 16;
  const auto hull = fg::u_dock_hull(L, B, Dp, w, top);
  const double section = B * Dp + 2 * w * (top - Dp);
  EXPECT_NEAR(hull.volume(), L * section, 1e-12 * L * section);
  EXPECT_DOUBLE_EQ(L * section, 40800.0);  // the number of the specification's dimensions
  const double area = L * (2 * B + 4 * top - 2 * Dp) + 2 * section;
  EXPECT_NEAR(hull.surface_area(), area, 1e-12 * area);
  const double z_bar = (B * Dp * Dp / 2 + 2 * w * (top - Dp) * (Dp + top) / 2) / section;
  EXPECT_LT((hull.centroid() - Eigen::Vector3d(L / 2, 0, z_bar)).norm(), 1e-12 * L);
  EXPECT_DOUBLE_EQ(hull.bounds()(0, 1), -B / 2);
  EXPECT_DOUBLE_EQ(hull.bounds()(1, 2), top);
  // The outer sides are split at the deck height (no T-junction in the end caps).
  EXPECT_TRUE(has_vertex(hull, 0, B / 2, Dp));
  EXPECT_TRUE(has_vertex(hull, L, -B / 2, Dp));
  EXPECT_EQ(hull.mesh().num_vertices(), 20);
  EXPECT_EQ(hull.mesh().num_triangles(), 2 * 10 + 16);
}

// Subdivision at stations (0 and L are ignored) adds a section of 10 vertices at each and
// changes nothing else: the same closed-form volume, exact to round-off.
TEST(UDockHull, StationsSubdivide) {
  const double L = 150, B = 40, Dp = 4.5, w = 4, top = 16;
  const std::vector<double> stations{0.0, 18.75, 37.5, 75.0, 150.0};
  const auto hull = fg::u_dock_hull(L, B, Dp, w, top, stations);
  EXPECT_EQ(hull.mesh().num_vertices(), 10 * 5);
  EXPECT_EQ(hull.mesh().num_triangles(), 20 * 4 + 16);
  const double volume = L * (B * Dp + 2 * w * (top - Dp));
  EXPECT_NEAR(hull.volume(), volume, 1e-12 * volume);
  for (double x : {18.75, 37.5, 75.0}) {
    int at_station = 0;
    for (Eigen::Index i = 0; i < hull.mesh().num_vertices(); ++i) {
      at_station += hull.mesh().vertices(i, 0) == x ? 1 : 0;
    }
    EXPECT_EQ(at_station, 10) << "x = " << x;
  }
}

// Each bad argument names its field, its value and the expectation (docs/conventions.md, "Errors").
TEST(UDockHull, RejectsBadArguments) {
  expect_input_error([] { fg::u_dock_hull(150, 40, 4.5, 20, 16); },
                     {"wall_width", "20", "breadth/2 = 20"});
  expect_input_error([] { fg::u_dock_hull(150, 40, 4.5, 4, 4.5); },
                     {"wall_top", "4.5", "pontoon_depth"});
  expect_input_error([] { fg::u_dock_hull(-1, 40, 4.5, 4, 16); }, {"length", "-1", "> 0"});
  expect_input_error([] { fg::u_dock_hull(150, 40, std::nan(""), 4, 16); },
                     {"pontoon_depth", "not finite"});
  expect_input_error([] { fg::u_dock_hull(150, 40, 4.5, 0, 16); }, {"wall_width", "> 0"});
  expect_input_error([] { fg::u_dock_hull(150, 40, 4.5, 4, INFINITY); }, {"wall_top"});
  expect_input_error([] { fg::u_dock_hull(150, 40, 4.5, 4, 16, {10, 160}); },
                     {"stations[1]", "160", "[0, length = 150]"});
  expect_input_error([] { fg::u_dock_hull(150, 40, 4.5, 4, 16, {10, 10}); },
                     {"stations[1]", "ascending"});
}

// ------------------------------------------------------------------------------------- Wigley

// Second-order convergence of the volume and the vertical centroid to the closed forms
// (L 100, B 10, T 6, D 10; grids 20×10 … 160×80, each halving the spacing; T/D = 0.6 puts
// exactly 6, 12, 24, 48 intervals below T). The triangulated surface interpolates the smooth
// form linearly, an error C h² + O(h⁴): the ratio of successive errors tends to 4; the bounds
// [3.6, 4.4] allow the O(h²) relative correction of the coarsest pair.
TEST(WigleyHull, VolumeConvergesAtSecondOrder) {
  const double L = 100, B = 10, T = 6, D = 10;
  const double V = wigley_volume(L, B, T, D), z_bar = wigley_centroid_z(L, B, T, D);
  std::vector<double> volume_error, centroid_error;
  for (int n : {10, 20, 40, 80}) {
    const auto hull = fg::wigley_hull(L, B, T, D, 2 * n, n);
    volume_error.push_back(std::abs(hull.volume() - V) / V);
    centroid_error.push_back(std::abs(hull.centroid().z() - z_bar) / D);
    std::printf("  wigley %3d x %2d: volume error %.3e, centroid z error %.3e\n", 2 * n, n,
                volume_error.back(), centroid_error.back());
  }
  for (std::size_t k = 0; k + 1 < volume_error.size(); ++k) {
    const double ratio = volume_error[k] / volume_error[k + 1];
    const double centroid_ratio = centroid_error[k] / centroid_error[k + 1];
    std::printf("  halving %zu: volume error ratio %.3f, centroid ratio %.3f\n", k, ratio,
                centroid_ratio);
    EXPECT_GT(ratio, 3.6);
    EXPECT_LT(ratio, 4.4);
    EXPECT_GT(centroid_ratio, 3.6);
    EXPECT_LT(centroid_ratio, 4.4);
  }
  // Sanity on the magnitude: with h/L = 1/160 the relative error C (h/L)² is far below 1e-3.
  EXPECT_LT(volume_error.back(), 1e-3);
}

// The part below the design waterline alone (depth = draft): V = 4/9 LBT, KB = 5T/8, both at
// second order (same reasoning and bounds as above).
TEST(WigleyHull, UnderwaterPartConvergesToClosedForm) {
  const double L = 100, B = 10, T = 6.25;
  std::vector<double> volume_error, centroid_error;
  for (int n : {8, 16, 32}) {
    const auto hull = fg::wigley_hull(L, B, T, T, 4 * n, n);
    volume_error.push_back(std::abs(hull.volume() - 4.0 / 9.0 * L * B * T) / (L * B * T));
    centroid_error.push_back(std::abs(hull.centroid().z() - 5.0 * T / 8.0) / T);
  }
  for (std::size_t k = 0; k + 1 < volume_error.size(); ++k) {
    std::printf("  underwater halving %zu: volume ratio %.3f, KB ratio %.3f\n", k,
                volume_error[k] / volume_error[k + 1], centroid_error[k] / centroid_error[k + 1]);
    EXPECT_NEAR(volume_error[k] / volume_error[k + 1], 4.0, 0.4);
    EXPECT_NEAR(centroid_error[k] / centroid_error[k + 1], 4.0, 0.4);
  }
}

// The default mesh: a grid line at z = T at every station, port–starboard symmetric (every
// vertex has its mirror, so ȳ vanishes to round-off), the widest point exactly B/2 (a station
// at L/2 on the z = T line), fore–aft symmetric (x̄ = L/2 to round-off), and no triangle with
// all three corners on the centreplane.
TEST(WigleyHull, DefaultMeshStructure) {
  const double L = 100, B = 10, T = 6, D = 10;
  const auto hull = fg::wigley_hull(L, B, T, D);
  const auto& v = hull.mesh().vertices;
  for (int i = 1; i < 40; ++i) {
    const double x = L * i / 40;
    const double y = wigley_half_breadth(x, T, L, B, T);
    EXPECT_TRUE(has_vertex(hull, x, y, T) && has_vertex(hull, x, -y, T)) << "x = " << x;
  }
  std::set<std::tuple<double, double, double>> points;
  for (Eigen::Index i = 0; i < v.rows(); ++i) points.insert({v(i, 0), v(i, 1), v(i, 2)});
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    EXPECT_EQ(points.count({v(i, 0), -v(i, 1) + 0.0, v(i, 2)}), 1u);
  }
  for (Eigen::Index t = 0; t < hull.mesh().num_triangles(); ++t) {
    const auto& tri = hull.mesh().triangles.row(t);
    EXPECT_FALSE(v(tri(0), 1) == 0 && v(tri(1), 1) == 0 && v(tri(2), 1) == 0) << "triangle " << t;
  }
  EXPECT_LT(std::abs(hull.centroid().y()), 1e-12 * L);
  // Mirrored cells choose mirrored diagonals, so the mesh is its own fore–aft mirror too.
  EXPECT_LT(std::abs(hull.centroid().x() - L / 2), 1e-12 * L);
  EXPECT_DOUBLE_EQ(hull.bounds()(1, 1), B / 2);
  EXPECT_DOUBLE_EQ(hull.bounds()(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(hull.bounds()(1, 0), L);
  EXPECT_DOUBLE_EQ(hull.bounds()(1, 2), D);
}

TEST(WigleyHull, RejectsBadArguments) {
  expect_input_error([] { fg::wigley_hull(100, 10, 6, 5); }, {"depth", "5", "draft = 6"});
  expect_input_error([] { fg::wigley_hull(100, 10, 6, 10, 1); }, {"n_length", "1"});
  expect_input_error([] { fg::wigley_hull(100, 10, 6, 10, 40, 1); }, {"n_depth", "1"});
  expect_input_error([] { fg::wigley_hull(100, std::nan(""), 6, 10); }, {"breadth"});
  expect_input_error([] { fg::wigley_hull(0, 10, 6, 10); }, {"length", "> 0"});
  EXPECT_NO_THROW(fg::wigley_hull(100, 10, 6, 6, 4, 1));  // depth = draft: deck at T
}

// ------------------------------------------------------------------------------------ offsets

// A box as a table (any stations and waterlines, all half-breadths B/2) is the box: V = LBD and
// the centroid at the middle, exact to round-off.
TEST(OffsetsHull, BoxTableIsExact) {
  const double L = 40, B = 12, D = 5;
  for (const auto& [x, z] : {std::pair{std::vector<double>{0, L}, std::vector<double>{0, D}},
                             std::pair{std::vector<double>{0, 3, 10, 17.5, 33, L},
                                       std::vector<double>{0, 0.5, 1.7, 5}}}) {
    const Eigen::MatrixXd h = Eigen::MatrixXd::Constant(x.size(), z.size(), B / 2);
    const auto hull = fg::offsets_hull(x, z, h, "box table");
    EXPECT_NEAR(hull.volume(), L * B * D, 1e-12 * L * B * D);
    EXPECT_LT((hull.centroid() - Eigen::Vector3d(L / 2, 0, D / 2)).norm(), 1e-12 * L);
    EXPECT_EQ(hull.source(), "box table");
  }
}

// A wedge with a stem line at x = 0 (an all-zero station) and a transom at x = L:
// h = (B/2) x/L is linear, so the mesh is exact: V = LBD/2, x̄ = 2L/3, z̄ = D/2.
TEST(OffsetsHull, StemLineAndTransomWedgeIsExact) {
  const double L = 30, B = 8, D = 4;
  const auto x = linspace(0, L, 6), z = linspace(0, D, 3);
  Eigen::MatrixXd h(x.size(), z.size());
  for (std::size_t i = 0; i < x.size(); ++i) h.row(i).setConstant(B / 2 * x[i] / L);
  const auto hull = fg::offsets_hull(x, z, h);
  EXPECT_NEAR(hull.volume(), L * B * D / 2, 1e-12 * L * B * D);
  EXPECT_LT((hull.centroid() - Eigen::Vector3d(2 * L / 3, 0, D / 2)).norm(), 1e-12 * L);
}

// A V-section prism with the keel line on the first waterline (zero half-breadths at z = 0):
// h = (B/2) z/D, exact: V = LBD/2, z̄ = 2D/3.
TEST(OffsetsHull, KeelLineVPrismIsExact) {
  const double L = 30, B = 8, D = 4;
  const auto x = linspace(0, L, 3), z = linspace(0, D, 5);
  Eigen::MatrixXd h(x.size(), z.size());
  for (std::size_t j = 0; j < z.size(); ++j) h.col(j).setConstant(B / 2 * z[j] / D);
  const auto hull = fg::offsets_hull(x, z, h);
  EXPECT_NEAR(hull.volume(), L * B * D / 2, 1e-12 * L * B * D);
  EXPECT_LT((hull.centroid() - Eigen::Vector3d(L / 2, 0, 2 * D / 3)).norm(), 1e-12 * L);
}

// A rising keel aft (to a transom) and a raked stem forward, the zeros of the lower waterlines
// at the end stations: h = κ max(0, z − ℓ(x)) with the profile ℓ(x) = max(Δz (i_a − i), 0,
// Δz (i − i_f)) through grid nodes. h is linear on each kept cell triangle (the cells cut by the
// profile keep the triangle above the diagonal it runs along), so the mesh is the exact solid:
// V = 2κ ∫ (Z − ℓ)²/2 dx, integrated by Simpson's rule on each piece where ℓ is linear (exact
// for the quadratic integrand). Round-off tolerance.
TEST(OffsetsHull, CutUpAndRakedStemProfileIsExact) {
  const int stations = 25, waterlines = 9, i_aft = 5, i_fwd = 16;
  const double dx = 4.0, dz = 0.75, kappa = 2.0;
  const auto x = linspace(0, dx * (stations - 1), stations - 1);
  const auto z = linspace(0, dz * (waterlines - 1), waterlines - 1);
  const double Z = z.back();
  auto profile = [&](double xx) {
    return std::max({dz * (i_aft - xx / dx), 0.0, dz * (xx / dx - i_fwd)});
  };
  Eigen::MatrixXd h(stations, waterlines);
  for (int i = 0; i < stations; ++i) {
    for (int j = 0; j < waterlines; ++j) {
      h(i, j) = kappa * dz * std::max(0, j - std::max({i_aft - i, 0, i - i_fwd}));
    }
  }
  ASSERT_EQ(h.row(stations - 1).maxCoeff(), 0.0);  // the stem line at the last station
  ASSERT_GT(h(0, waterlines - 1), 0.0);            // a transom at the first
  const auto hull = fg::offsets_hull(x, z, h, "cut-up");
  double volume = 0;
  for (const auto& [a, b] : {std::pair{0.0, dx * i_aft}, std::pair{dx * i_aft, dx * i_fwd},
                             std::pair{dx * i_fwd, x.back()}}) {
    auto g = [&](double xx) { return std::pow(Z - profile(xx), 2) / 2; };
    volume += 2 * kappa * (b - a) / 6 * (g(a) + 4 * g((a + b) / 2) + g(b));
  }
  EXPECT_NEAR(hull.volume(), volume, 1e-12 * volume);
}

// The table sampled from the Wigley form converges to the closed form at second order (the
// same reasoning and bounds as WigleyHull.VolumeConvergesAtSecondOrder); a table in its own
// proportions (L 120, B 16, T 5, D 8 sampled on 0 … D with a line at T).
TEST(OffsetsHull, WigleyTableConvergesToClosedForm) {
  const double L = 120, B = 16, T = 5, D = 8;
  std::vector<double> error;
  for (int n : {6, 12, 24, 48}) {
    const auto x = linspace(0, L, 4 * n);
    auto z = linspace(0, T, n);
    const auto upper = linspace(T, D, n);
    z.insert(z.end(), upper.begin() + 1, upper.end());
    Eigen::MatrixXd h(x.size(), z.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (std::size_t j = 0; j < z.size(); ++j) h(i, j) = wigley_half_breadth(x[i], z[j], L, B, T);
    }
    error.push_back(std::abs(fg::offsets_hull(x, z, h).volume() - wigley_volume(L, B, T, D)));
  }
  for (std::size_t k = 0; k + 1 < error.size(); ++k) {
    std::printf("  offsets wigley halving %zu: volume error ratio %.3f\n", k,
                error[k] / error[k + 1]);
    EXPECT_NEAR(error[k] / error[k + 1], 4.0, 0.4);
  }
}

// Half-breadths that are round-off away from zero (here 1e-14 m on a 6 m hull) are taken as
// zero rather than producing sliver triangles; the result is the V-prism's exact volume up to
// the neglected 1e-14 m widths.
TEST(OffsetsHull, TinyHalfBreadthsCollapse) {
  const auto x = linspace(0, 10, 2), z = linspace(0, 2, 2);
  Eigen::MatrixXd h(3, 3);
  h << 1e-14, 1.5, 3, 0, 1.5, 3, 1e-14, 1.5, 3;
  const auto hull = fg::offsets_hull(x, z, h);
  EXPECT_NEAR(hull.volume(), 10 * 6 * 2 / 2.0, 1e-9);
}

TEST(OffsetsHull, RejectsBadTables) {
  const std::vector<double> x{0, 5, 10}, z{0, 1, 2};
  const Eigen::MatrixXd h = Eigen::MatrixXd::Constant(3, 3, 2.0);
  expect_input_error([&] { fg::offsets_hull(x, z, Eigen::MatrixXd::Constant(3, 2, 2.0), "t"); },
                     {"'t'", "half_breadths has shape 3 × 2", "3 × 3"});
  expect_input_error([&] { fg::offsets_hull({0}, z, Eigen::MatrixXd::Constant(1, 3, 2.0)); },
                     {"stations_x has 1 entries", "at least 2"});
  expect_input_error([&] { fg::offsets_hull(x, {1}, Eigen::MatrixXd::Constant(3, 1, 2.0)); },
                     {"waterlines_z has 1 entries"});
  expect_input_error([&] { fg::offsets_hull({0, 5, 5}, z, h); },
                     {"stations_x[2] = 5", "stations_x[1] = 5", "ascending"});
  expect_input_error([&] { fg::offsets_hull(x, {0, 2, 1}, h); }, {"waterlines_z[2] = 1"});
  expect_input_error([&] { fg::offsets_hull(x, {0, NAN, 2}, h); },
                     {"waterlines_z[1]", "not finite"});
  Eigen::MatrixXd negative = h;
  negative(1, 2) = -0.5;
  expect_input_error([&] { fg::offsets_hull(x, z, negative, "rv.csv"); },
                     {"'rv.csv'", "half_breadths[1][2]", "x = 5", "z = 2", "-0.5", "negative"});
  Eigen::MatrixXd nan = h;
  nan(2, 0) = NAN;
  expect_input_error([&] { fg::offsets_hull(x, z, nan); }, {"half_breadths[2][0]", "not finite"});
  expect_input_error([&] { fg::offsets_hull(x, z, Eigen::MatrixXd::Zero(3, 3)); },
                     {"every half-breadth is zero"});
}

// Zeros that pinch the surface (an all-zero station between stations with breadth: two solids
// touching along a line; an isolated zero inside the table: the skins touching at a point) are
// not a closed manifold hull; the error names the entry.
TEST(OffsetsHull, RejectsPinchingZeros) {
  const std::vector<double> x{0, 5, 10, 15, 20}, z{0, 1, 2, 3};
  Eigen::MatrixXd h = Eigen::MatrixXd::Constant(5, 4, 2.0);
  h.row(2).setZero();
  expect_input_error([&] { fg::offsets_hull(x, z, h); }, {"pinch", "station 2 (x = 10 m)"});
  h.setConstant(2.0);
  h(2, 1) = 0.0;
  expect_input_error([&] { fg::offsets_hull(x, z, h); },
                     {"pinch the hull to a point", "station 2 (x = 10 m), waterline 1 (z = 1 m)"});
}

// The shipped reference vessel (data/vessels, written by make_rv115.py): the STL is the mesh
// offsets_hull builds from the shipped table. Binary STL stores float32 coordinates, so the
// volume agrees to float32 round-off (1e-6 relative, a few ulp of 2^-24 ≈ 6e-8 per coordinate
// accumulated over the sum) and the counts agree exactly.
TEST(OffsetsHull, ShippedRv115MeshMatchesItsTable) {
  // data/vessels of the source tree (not found from __FILE__, which ccache's base_dir makes
  // relative to the build directory).
  const std::string dir = std::string(FLOATDOCK_SOURCE_DIR) + "/data/vessels/";
  std::ifstream csv(dir + "rv115_offsets.csv");
  ASSERT_TRUE(csv.good()) << "missing " << dir << "rv115_offsets.csv";
  std::vector<double> x, z;
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream cells(line);
    std::string cell;
    std::vector<std::string> fields;
    while (std::getline(cells, cell, ',')) fields.push_back(cell);
    if (z.empty()) {  // the header: a label, then the waterline heights
      for (std::size_t k = 1; k < fields.size(); ++k) z.push_back(std::stod(fields[k]));
      continue;
    }
    x.push_back(std::stod(fields[0]));
    rows.emplace_back();
    for (std::size_t k = 1; k < fields.size(); ++k) rows.back().push_back(std::stod(fields[k]));
  }
  Eigen::MatrixXd h(rows.size(), z.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), z.size()) << "row " << i;
    for (std::size_t j = 0; j < z.size(); ++j) h(i, j) = rows[i][j];
  }
  const auto from_table = fg::offsets_hull(x, z, h, "rv115_offsets.csv");
  const auto from_file = fg::Hull::from_file(dir + "rv115.stl");
  EXPECT_EQ(from_file.mesh().num_triangles(), from_table.mesh().num_triangles());
  EXPECT_EQ(from_file.mesh().num_vertices(), from_table.mesh().num_vertices());
  EXPECT_NEAR(from_file.volume(), from_table.volume(), 1e-6 * from_table.volume());
  EXPECT_LT((from_file.centroid() - from_table.centroid()).norm(), 1e-5);
  EXPECT_LT((from_file.bounds() - from_table.bounds()).cwiseAbs().maxCoeff(), 1e-5);
  // The specification's main dimensions (docs/reference_dock.md): L 115, B 22, D 10.
  EXPECT_NEAR(from_table.bounds()(1, 0) - from_table.bounds()(0, 0), 115.0, 1e-9);
  EXPECT_NEAR(from_table.bounds()(1, 1) - from_table.bounds()(0, 1), 22.0, 1e-9);
  EXPECT_NEAR(from_table.bounds()(1, 2) - from_table.bounds()(0, 2), 10.0, 1e-9);
}
