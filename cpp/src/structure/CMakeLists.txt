# Sources of the structure area.
# The CHOLMOD adapter: the only file that sees cholmod.h (docs/architecture.md, "Narrow adapters").
floatdock_add_adapter(floatdock_cholmod_adapter SOURCES sparse_cholesky_cholmod.cpp
                      LIBRARIES CHOLMOD::CHOLMOD)
# The girder's section properties and Timoshenko beam FE (uses SparseCholesky, not CHOLMOD).
target_sources(floatdock_core PRIVATE beam_model.cpp beam_pair.cpp section_properties.cpp)
