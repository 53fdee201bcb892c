# GoogleTest suite of the structure area.
floatdock_add_test(structure_test
  sparse_cholesky_method_test.cpp
  sparse_cholesky_allocation_test.cpp
  sparse_cholesky_input_test.cpp
  beam_section_test.cpp
  beam_model_test.cpp)
