# Sources of the hydrostatics area: the clipping kernel, hull hydrostatics, equilibrium, GZ.
target_sources(floatdock_core PRIVATE
  clipped_integrals.cpp
  curves.cpp
  dock_criteria.cpp
  equilibrium.cpp
  floating_pose.cpp
  hull_hydrostatics.cpp
  tank.cpp)
