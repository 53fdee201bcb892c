# Compiler flags of floatdock's own targets: the warnings policy and the sanitizer build
# (docs/development.md).

# Warnings. Every target of floatdock (floatdock_core and its adapters, the extension module, the
# GoogleTest executables, the benchmarks) compiles with FLOATDOCK_WARNING_FLAGS, and on GCC with
# -Werror while FLOATDOCK_WARNINGS_AS_ERRORS is ON (the default; turn it off to try a compiler
# the code was not built with yet). Third-party headers never warn: they are SYSTEM includes
# (floatdock_system_includes below).
option(FLOATDOCK_WARNINGS_AS_ERRORS "Make warnings in floatdock's own code errors (GCC)" ON)
set(FLOATDOCK_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Woverloaded-virtual)

# floatdock_warnings(TARGET...): the warning flags (and -Werror) on floatdock's own targets.
function(floatdock_warnings)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    return()
  endif()
  foreach(target ${ARGN})
    target_compile_options(${target} PRIVATE ${FLOATDOCK_WARNING_FLAGS})
    if(FLOATDOCK_WARNINGS_AS_ERRORS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endforeach()
endfunction()

# floatdock_system_includes(TARGET...): the include directories of these third-party (imported)
# targets are SYSTEM (-isystem) for their consumers, so that warnings in Eigen, CGAL, SUNDIALS,
# SuiteSparse, pybind11, Python or GoogleTest headers are not reported as ours. CMake already
# treats an imported target's includes so unless NO_SYSTEM_FROM_IMPORTED is set; this states it
# for every dependency, whatever the consumer sets.
function(floatdock_system_includes)
  foreach(target ${ARGN})
    if(NOT TARGET ${target})
      continue()
    endif()
    get_target_property(aliased ${target} ALIASED_TARGET)
    if(aliased)
      set(target ${aliased})
    endif()
    get_target_property(directories ${target} INTERFACE_INCLUDE_DIRECTORIES)
    if(directories)
      set_property(TARGET ${target} APPEND PROPERTY
                   INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${directories})
    endif()
  endforeach()
endfunction()

# Sanitizers. FLOATDOCK_SANITIZE is a list as -fsanitize= takes it (address,undefined for
# `bash scripts/quickstart sanitize`): every target is compiled and linked with it, with frame
# pointers for readable stacks and -fno-sanitize-recover=all, so that the first finding ends the
# test that made it (with ASAN_OPTIONS/UBSAN_OPTIONS halt_on_error=1, as the quickstart sets).
# Meant for the C++ library and tests (FLOATDOCK_BUILD_PYTHON=OFF): the extension module would
# need the sanitizer runtime preloaded into Python.
set(FLOATDOCK_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as -fsanitize= takes them (e.g. address,undefined); empty: none")
if(FLOATDOCK_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "FLOATDOCK_SANITIZE needs GCC or Clang")
  endif()
  if(FLOATDOCK_BUILD_PYTHON)
    message(WARNING "FLOATDOCK_SANITIZE with FLOATDOCK_BUILD_PYTHON: the extension module needs "
                    "the sanitizer runtime preloaded into Python (LD_PRELOAD)")
  endif()
  add_compile_options(-fsanitize=${FLOATDOCK_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FLOATDOCK_SANITIZE})
endif()
