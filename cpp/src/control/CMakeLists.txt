# Sources of the control area: the controller interface and the built-in controllers.
target_sources(floatdock_core PRIVATE
  controller.cpp
  modified_p_controller.cpp
  pi_controller.cpp
  schedule_controller.cpp
  trajectory_controller.cpp)
