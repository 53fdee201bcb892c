# System libraries (Debian 12 packages, see docs/architecture.md, "Build"). Every one is REQUIRED: a
# missing package fails at configure time with CMake's message naming it, not at link time.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS ida nvecserial sunlinsoldense sunlinsolklu
             sunmatrixdense sunmatrixsparse)
if(SUNDIALS_VERSION VERSION_GREATER_EQUAL 7)
  message(FATAL_ERROR "floatdock targets the SUNDIALS 6.x API (found ${SUNDIALS_VERSION}); "
                      "SUNContext_Create and the error handlers changed in 7.0.")
endif()
find_package(CHOLMOD REQUIRED)
# CGAL 5.5 prints a policy warning under CMake 4; it is harmless.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)

# Their headers are SYSTEM includes (FloatdockCompilerFlags.cmake): warnings in them are not ours.
floatdock_system_includes(Eigen3::Eigen CHOLMOD::CHOLMOD CGAL::CGAL SUNDIALS::ida
                          SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunlinsolklu
                          SUNDIALS::sunmatrixdense SUNDIALS::sunmatrixsparse)
