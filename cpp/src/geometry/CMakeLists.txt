# Sources of the geometry area. CGAL is confined to cgal_adapter.cpp (one slow translation unit).
target_sources(floatdock_core PRIVATE
  hull.cpp
  height_map.cpp
  hull_builders.cpp
  hull_sections.cpp
  mesh_io.cpp
  mesh_validation.cpp
  triangle_mesh.cpp)
floatdock_add_adapter(floatdock_cgal_adapter SOURCES cgal_adapter.cpp LIBRARIES CGAL::CGAL)
