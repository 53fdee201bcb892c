# Sources of the dynamics area: rigid-body mass matrix, Coriolis, gravity, Newton–Euler residual.
target_sources(floatdock_core PRIVATE
  rigid_body.cpp)
