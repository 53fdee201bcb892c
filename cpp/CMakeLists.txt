# floatdock_core: the one static library of the engine. Each area adds its sources from its own
# folder; third-party adapters are OBJECT libraries so that CGAL, SUNDIALS and CHOLMOD headers
# and compile flags reach only their adapter .cpp files (docs/architecture.md, "Narrow adapters").
add_library(floatdock_core STATIC)
target_include_directories(floatdock_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(floatdock_core PUBLIC Eigen3::Eigen)
floatdock_warnings(floatdock_core)

# floatdock_add_adapter(NAME SOURCES... LIBRARIES ...): an OBJECT library whose objects go into
# floatdock_core, compiled with the third-party target's usage requirements, linked link-only.
function(floatdock_add_adapter name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} OBJECT ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/cpp/include")
  target_link_libraries(${name} PRIVATE Eigen3::Eigen ${ARG_LIBRARIES})
  floatdock_warnings(${name})
  target_sources(floatdock_core PRIVATE $<TARGET_OBJECTS:${name}>)
  foreach(lib ${ARG_LIBRARIES})
    target_link_libraries(floatdock_core PRIVATE "$<LINK_ONLY:${lib}>")
  endforeach()
endfunction()

add_subdirectory(src/core)
add_subdirectory(src/geometry)
add_subdirectory(src/hydrostatics)
add_subdirectory(src/hydraulics)
add_subdirectory(src/mooring)
add_subdirectory(src/contact)
add_subdirectory(src/dynamics)
add_subdirectory(src/hydrodynamics)
add_subdirectory(src/simulation)
add_subdirectory(src/structure)
add_subdirectory(src/control)
add_subdirectory(src/cranes)
