# Sources of the structure area.
# The CHOLMOD adapter: the only file that sees cholmod.h (ARCHITECTURE.md, "narrow adapters").
floatdock_add_adapter(floatdock_cholmod_adapter SOURCES sparse_cholesky_cholmod.cpp
                      LIBRARIES CHOLMOD::CHOLMOD)
