# GoogleTest suite of the hydraulics area.
floatdock_add_test(hydraulics_test pipe_network_test.cpp pumps_test.cpp)
