// Mesh files: each format round-trips a box exactly (17 digits), a WAMIT .gdf half-hull with a
// plane of symmetry unfolds into the closed whole, and unreadable files give clear errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "floatdock/core/errors.hpp"
#include "floatdock/geometry/hull.hpp"
#include "floatdock/geometry/hull_builders.hpp"
#include "floatdock/geometry/mesh_io.hpp"
#include "floatdock/geometry/mesh_validation.hpp"

namespace fg = floatdock::geometry;

namespace {
std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}
}  // namespace

class MeshFormatRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshFormatRoundTrip, BoxSurvivesWriteAndRead) {
  const auto box = fg::box_hull(150.0, 40.0, 4.5);
  const std::string path = temp_path("box." + GetParam());
  box.to_file(path);
  const auto read = fg::Hull::from_file(path);
  EXPECT_EQ(read.mesh().num_vertices(), 8);
  EXPECT_EQ(read.mesh().num_triangles(), 12);
  // Binary STL stores float32: relative 6e-8; the other formats keep 17 digits.
  const double tol = GetParam() == "stl" ? 1e-6 : 1e-12;
  EXPECT_NEAR(read.volume(), box.volume(), tol * box.volume());
  EXPECT_LT((read.centroid() - box.centroid()).norm(), tol * 150.0);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, MeshFormatRoundTrip,
                         ::testing::Values("stl", "obj", "off", "ply", "gdf"));

TEST(GdfReader, UnfoldsThePlaneOfSymmetryY) {
  // The port half (y ≥ 0) of a 10 × 4 × 2 box, with ISY = 1: five quads, the centre plane
  // y = 0 left open as WAMIT expects. Unfolded, it is the closed box of volume 80 m³.
  std::ostringstream gdf;
  gdf << "half box\n1.0 9.80665\n0 1\n5\n"
      << "0 0 0  0 2 0  10 2 0  10 0 0\n"   // bottom, normal −z
      << "0 0 2  10 0 2  10 2 2  0 2 2\n"   // deck, +z
      << "0 2 0  0 2 2  10 2 2  10 2 0\n"   // port side y = 2, +y
      << "0 0 0  0 0 2  0 2 2  0 2 0\n"     // transom x = 0, −x
      << "10 0 0  10 2 0  10 2 2  10 0 2\n";  // bow x = 10, +x
  std::istringstream in(gdf.str());
  const auto mesh = fg::closed_mesh_from_soup(fg::read_gdf(in, "half.gdf"), "half.gdf");
  const auto integrals = fg::mesh_integrals(mesh);
  EXPECT_NEAR(integrals.volume, 80.0, 1e-12);
  EXPECT_NEAR(integrals.centroid.y(), 0.0, 1e-14);
}

TEST(MeshFiles, MissingFileIsFileNotFound) {
  EXPECT_THROW(fg::Hull::from_file(temp_path("does-not-exist.stl")), floatdock::FileNotFound);
}

TEST(MeshFiles, UnsupportedExtension) {
  try {
    fg::Hull::from_file(temp_path("hull.step"));
    FAIL();
  } catch (const floatdock::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported extension 'step'"), std::string::npos);
  }
}

TEST(MeshFiles, GarbageOffIsAParseError) {
  const std::string path = temp_path("garbage.off");
  write_text(path, "OFF\n3 1 0\n0 0 zero\n");
  EXPECT_THROW(fg::Hull::from_file(path), floatdock::MeshError);
}

TEST(MeshFiles, TruncatedGdfNamesThePanel) {
  const std::string path = temp_path("short.gdf");
  write_text(path, "x\n1 9.81\n0 0\n2\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1\n");
  try {
    fg::Hull::from_file(path);
    FAIL();
  } catch (const floatdock::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("of panel 2"), std::string::npos) << e.what();
  }
}

TEST(MeshFiles, EmptyStlIsAnError) {
  const std::string path = temp_path("empty.stl");
  write_text(path, "");
  EXPECT_THROW(fg::Hull::from_file(path), floatdock::MeshError);
}
