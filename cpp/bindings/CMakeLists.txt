# floatdock._core: the one extension module. NO_EXTRAS keeps pybind11 from adding -flto, which
# with GCC 12 + CGAL 5.5 makes PMP code segfault inside the module (docs/architecture.md, "Build").
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
floatdock_system_includes(pybind11::headers pybind11::module pybind11::pybind11 Python::Module)

pybind11_add_module(_core NO_EXTRAS
  module.cpp
  bind_core.cpp
  bind_dynamics.cpp
  bind_geometry.cpp
  bind_hydraulics.cpp
  bind_hydrodynamics.cpp
  bind_hydrostatics.cpp
  bind_mooring.cpp
  bind_contact.cpp
  bind_control.cpp
  bind_coupled_model.cpp
  bind_saved_state.cpp
  bind_simulation.cpp
  bind_structure.cpp)
target_link_libraries(_core PRIVATE floatdock_core)
target_compile_definitions(_core PRIVATE FLOATDOCK_VERSION="${PROJECT_VERSION}")
set_target_properties(_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
floatdock_warnings(_core)

install(TARGETS _core LIBRARY DESTINATION floatdock)

# The reference models travel with the package (floatdock/data), so that `floatdock run` and
# users find FD150 and RV115 after a plain install.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/data/docks" "${PROJECT_SOURCE_DIR}/data/vessels"
                  "${PROJECT_SOURCE_DIR}/data/scenarios" "${PROJECT_SOURCE_DIR}/data/sweeps"
        DESTINATION floatdock/data
        FILES_MATCHING PATTERN "*.toml" PATTERN "*.stl" PATTERN "*.csv" PATTERN "*.nc")
