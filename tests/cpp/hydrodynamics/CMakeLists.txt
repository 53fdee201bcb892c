# GoogleTest suite of the hydrodynamics area.
floatdock_add_test(hydrodynamics_test hydrodynamic_table_test.cpp box_estimate_test.cpp)
