# GoogleTest suite of the control area.
floatdock_add_test(control_test
  controller_test.cpp
  pi_controller_test.cpp
  schedule_controller_test.cpp
  trajectory_controller_test.cpp)
