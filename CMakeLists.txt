cmake_minimum_required(VERSION 3.20)
# One version for the package and the library: pyproject.toml's (scikit-build-core passes it).
if(NOT DEFINED SKBUILD_PROJECT_VERSION)
  file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _version_line
       REGEX "^version = \"[0-9.]+\"")
  string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" SKBUILD_PROJECT_VERSION "${_version_line}")
endif()
project(floatdock VERSION ${SKBUILD_PROJECT_VERSION} LANGUAGES CXX)

# The whole engine is one static library (floatdock_core) linked into one Python extension
# module (floatdock._core). GoogleTest binaries link the same library.
option(FLOATDOCK_BUILD_PYTHON "Build the Python extension module floatdock._core" ON)
option(FLOATDOCK_BUILD_TESTS "Build the C++ test suite (GoogleTest, run by ctest)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Never LTO: with GCC 12 and CGAL 5.5, LTO turns PMP::clip into a segfault (docs/architecture.md,
# "Build").
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

find_program(FLOATDOCK_CCACHE ccache)
if(FLOATDOCK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${FLOATDOCK_CCACHE}")
endif()

include(FloatdockCompilerFlags)
include(FloatdockDependencies)

add_subdirectory(cpp)

if(FLOATDOCK_BUILD_PYTHON)
  add_subdirectory(cpp/bindings)
endif()

if(FLOATDOCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

option(FLOATDOCK_BUILD_BENCHMARKS "Build the C++ benchmark programs in benchmarks/cpp" OFF)
if(FLOATDOCK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks/cpp)
endif()
