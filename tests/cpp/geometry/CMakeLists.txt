# GoogleTest suite of the geometry area.
floatdock_add_test(geometry_test height_map_test.cpp mesh_integrals_test.cpp mesh_validation_test.cpp mesh_io_test.cpp hull_builders_test.cpp)
# hull_builders_test.cpp reads data/vessels of the source tree. Only that file is told where the
# tree is: an absolute path in the flags makes ccache miss in another clone (scripts/quickstart).
set_source_files_properties(hull_builders_test.cpp PROPERTIES
  COMPILE_DEFINITIONS "FLOATDOCK_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
