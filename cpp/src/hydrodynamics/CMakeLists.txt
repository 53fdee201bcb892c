# Sources of the hydrodynamics area: added mass and damping tables vs draught, box estimate.
target_sources(floatdock_core PRIVATE
  hydrodynamic_table.cpp
  box_estimate.cpp)
