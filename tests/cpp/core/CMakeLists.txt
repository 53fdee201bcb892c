# GoogleTest suite of the core area.
floatdock_add_test(core_test spatial_test.cpp environment_test.cpp)
