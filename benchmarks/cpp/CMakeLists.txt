# C++ benchmark programs: each prints its figures (and a ratio against a peer where one exists).
# They are never run as tests; scripts/quickstart bench runs them.
function(floatdock_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE floatdock_core)
  floatdock_warnings(${name})
endfunction()
floatdock_add_benchmark(bench_sparse_cholesky bench_sparse_cholesky.cpp)
floatdock_add_benchmark(bench_hydrostatics_fd150 bench_hydrostatics_fd150.cpp)
floatdock_add_benchmark(bench_girder bench_girder.cpp)
floatdock_add_benchmark(bench_catenary bench_catenary.cpp)
floatdock_add_benchmark(bench_network bench_network.cpp)
