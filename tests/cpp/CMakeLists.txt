# GoogleTest suites, one executable per area, each registered with ctest test by test.
find_package(GTest REQUIRED)
include(GoogleTest)
floatdock_system_includes(GTest::gtest GTest::gtest_main GTest::GTest GTest::Main)

# floatdock_add_test(NAME SOURCES...): a test executable linked with floatdock_core.
function(floatdock_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE floatdock_core GTest::gtest_main)
  floatdock_warnings(${name})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/cpp/common")
  # Each executable's scratch files (::testing::TempDir()) in its own build folder, so that ctest
  # -j and other build directories (build/sanitize) never share a file.
  set(scratch "${CMAKE_CURRENT_BINARY_DIR}/${name}_tmp")
  file(MAKE_DIRECTORY "${scratch}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "TEST_TMPDIR=${scratch}")
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(hydrostatics)
add_subdirectory(hydraulics)
add_subdirectory(mooring)
add_subdirectory(contact)
add_subdirectory(dynamics)
add_subdirectory(hydrodynamics)
add_subdirectory(simulation)
add_subdirectory(structure)
add_subdirectory(control)
