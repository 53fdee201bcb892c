# Sources of the hydraulics area: friction laws, the network model and rows, the steady solver.
target_sources(floatdock_core PRIVATE
  friction.cpp
  pipe_network.cpp
  steady_solver.cpp)
