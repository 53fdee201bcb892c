# GoogleTest suite of the mooring area.
floatdock_add_test(mooring_test catenary_test.cpp mooring_line_set_test.cpp
  dock_vessel_links_test.cpp)
