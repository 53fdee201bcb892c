# GoogleTest suite of the simulation area.
floatdock_add_test(simulation_test
  ida_integrator_accuracy_test.cpp
  ida_integrator_allocation_test.cpp
  ida_integrator_events_test.cpp
  ida_integrator_failure_test.cpp
  coupled_system_test.cpp
  floating_body_liftoff_test.cpp)
