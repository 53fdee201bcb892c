# Sources of the hydraulics area: friction laws, the network model (its build and its rows),
# the steady solver.
target_sources(floatdock_core PRIVATE
  friction.cpp
  pipe_network.cpp
  pipe_network_build.cpp
  steady_solver.cpp)
