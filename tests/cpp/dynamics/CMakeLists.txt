# GoogleTest suite of the dynamics area.
floatdock_add_test(dynamics_test rigid_body_test.cpp heave_decay_ida_test.cpp)
