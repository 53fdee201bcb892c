# Sources of the mooring area: the elastic catenary, a body's line set, dock–vessel ropes/fenders.
target_sources(floatdock_core PRIVATE
  catenary.cpp
  dock_vessel_links.cpp
  mooring_line_set.cpp)
