# GoogleTest suite of the hydrostatics area.
floatdock_add_test(hydrostatics_test
  clipped_integrals_test.cpp
  dock_criteria_test.cpp
  equilibrium_test.cpp
  tank_box_test.cpp
  tank_set_test.cpp)
