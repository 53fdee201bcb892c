#include "floatdock/geometry/hull_builders.hpp"

#include "floatdock/core/errors.hpp"

namespace floatdock::geometry {

Hull box_hull(double length, double breadth, double depth) {
  require_positive("box length (m)", length);
  require_positive("box breadth (m)", breadth);
  require_positive("box depth (m)", depth);
  TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  const double y = breadth / 2.0;
  // Vertex k has x = L if bit 0, y = +B/2 if bit 1, z = D if bit 2.
  for (int k = 0; k < 8; ++k) {
    mesh.vertices.row(k) << ((k & 1) ? length : 0.0), ((k & 2) ? y : -y), ((k & 4) ? depth : 0.0);
  }
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.triangles.resize(12, 3);
  mesh.triangles << 0, 2, 3, 0, 3, 1,  // bottom z = 0 (normal −z)
      4, 5, 7, 4, 7, 6,                // deck z = D (+z)
      0, 1, 5, 0, 5, 4,                // starboard side y = −B/2 (−y)
      2, 6, 7, 2, 7, 3,                // port side y = +B/2 (+y)
      0, 4, 6, 0, 6, 2,                // transom x = 0 (−x)
      1, 3, 7, 1, 7, 5;                // bow x = L (+x)
  return Hull(std::move(mesh), "Hull.box");
}

}  // namespace floatdock::geometry
