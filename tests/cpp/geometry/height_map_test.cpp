// Hull-bottom height map by ray shooting, against the closed-form lower surface of an
// octahedron |x| + |y| + |z| ≤ a: z_bottom = −(a − |x| − |y|). Exact at the samples up to the
// ray–triangle intersection round-off (1e-12).
#include <gtest/gtest.h>

#include <cmath>

#include "floatdock/core/errors.hpp"
#include "floatdock/geometry/height_map.hpp"
#include "floatdock/geometry/hull_builders.hpp"

namespace fg = floatdock::geometry;

namespace {
fg::Hull octahedron(double a) {
  fg::TriangleMesh mesh;
  mesh.vertices.resize(6, 3);
  mesh.vertices << a, 0, 0, -a, 0, 0, 0, a, 0, 0, -a, 0, 0, 0, a, 0, 0, -a;
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return fg::Hull(mesh, "octahedron");
}
}  // namespace

TEST(HeightMap, OctahedronLowerSurface) {
  const double a = 2.0;
  const std::vector<double> x{-1.5, -0.7, 0.1, 0.9, 1.3}, y{-1.05, -0.3, 0.2, 0.6};
  const auto map = fg::hull_bottom_height_map(octahedron(a), x, y);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = 0; j < y.size(); ++j) {
      const double expected = std::abs(x[i]) + std::abs(y[j]) <= a
                                  ? -(a - std::abs(x[i]) - std::abs(y[j]))
                                  : NAN;
      const double got = map.z_bottom()(static_cast<Eigen::Index>(i),
                                        static_cast<Eigen::Index>(j));
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(got)) << x[i] << ", " << y[j];
      } else {
        EXPECT_NEAR(got, expected, 1e-12) << x[i] << ", " << y[j];
      }
    }
  }
}

TEST(HeightMap, BilinearBetweenSamplesAndNanOutside) {
  // A box's bottom is flat at z = 0: any interpolated value is 0 inside, NaN outside the grid.
  const auto map = fg::hull_bottom_height_map(fg::box_hull(10, 4, 2), {0.5, 5.0, 9.5},
                                              {-1.5, 0.0, 1.5});
  EXPECT_NEAR(map.height_at(3.3, 0.7), 0.0, 1e-14);
  EXPECT_TRUE(std::isnan(map.height_at(11.0, 0.0)));
  EXPECT_TRUE(std::isnan(fg::hull_bottom_height_map(fg::box_hull(10, 4, 2), {20.0}, {0.0})
                             .height_at(20.0, 0.0)));
}

TEST(HeightMap, RejectsUnsortedGrids) {
  EXPECT_THROW(fg::hull_bottom_height_map(fg::box_hull(1, 1, 1), {0.5, 0.2}, {0.0}),
               floatdock::InputError);
  EXPECT_THROW(fg::hull_bottom_height_map(fg::box_hull(1, 1, 1), {}, {0.0}),
               floatdock::InputError);
}
