# FindCHOLMOD: SuiteSparse's CHOLMOD (sparse Cholesky), as one imported target CHOLMOD::CHOLMOD.
#
# Newer SuiteSparse (>= 7) ships a CMake package config; Debian 12's SuiteSparse 5.12 ships
# neither a config nor .pc files, so we fall back to finding the header and the libraries.
# CHOLMOD's static dependencies (AMD, CAMD, COLAMD, CCOLAMD, SuiteSparse_config) are linked
# explicitly because the shared libcholmod does not always pull them in for static consumers.

find_package(CHOLMOD CONFIG QUIET NO_MODULE)
if(TARGET SuiteSparse::CHOLMOD)
  if(NOT TARGET CHOLMOD::CHOLMOD)
    add_library(CHOLMOD::CHOLMOD INTERFACE IMPORTED)
    target_link_libraries(CHOLMOD::CHOLMOD INTERFACE SuiteSparse::CHOLMOD)
  endif()
  set(CHOLMOD_FOUND TRUE)
  return()
endif()

find_path(CHOLMOD_INCLUDE_DIR NAMES cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY NAMES cholmod)
foreach(_dep amd camd colamd ccolamd suitesparseconfig)
  string(TOUPPER "${_dep}" _DEP)
  find_library(CHOLMOD_${_DEP}_LIBRARY NAMES ${_dep})
endforeach()

if(CHOLMOD_INCLUDE_DIR AND EXISTS "${CHOLMOD_INCLUDE_DIR}/cholmod_core.h")
  file(STRINGS "${CHOLMOD_INCLUDE_DIR}/cholmod_core.h" _cholmod_version_lines
       REGEX "#define CHOLMOD_(MAIN|SUB|SUBSUB)_VERSION[ \t]+[0-9]+")
  foreach(_part MAIN SUB SUBSUB)
    string(REGEX REPLACE ".*#define CHOLMOD_${_part}_VERSION[ \t]+([0-9]+).*" "\\1"
                         _cholmod_${_part} "${_cholmod_version_lines}")
  endforeach()
  set(CHOLMOD_VERSION "${_cholmod_MAIN}.${_cholmod_SUB}.${_cholmod_SUBSUB}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD
  REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR CHOLMOD_AMD_LIBRARY CHOLMOD_COLAMD_LIBRARY
                CHOLMOD_SUITESPARSECONFIG_LIBRARY
  VERSION_VAR CHOLMOD_VERSION
  REASON_FAILURE_MESSAGE "install Debian's libsuitesparse-dev")

if(CHOLMOD_FOUND AND NOT TARGET CHOLMOD::CHOLMOD)
  add_library(CHOLMOD::CHOLMOD UNKNOWN IMPORTED)
  set(_cholmod_deps "")
  foreach(_DEP AMD CAMD COLAMD CCOLAMD SUITESPARSECONFIG)
    if(CHOLMOD_${_DEP}_LIBRARY)
      list(APPEND _cholmod_deps "${CHOLMOD_${_DEP}_LIBRARY}")
    endif()
  endforeach()
  set_target_properties(CHOLMOD::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_cholmod_deps}")
endif()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY)
