# FindSuiteSparse: SuiteSparse 5.12 (Debian 12) ships no CMake config.
# Components: SPQR CHOLMOD (CHOLMOD's dependencies AMD COLAMD CAMD CCOLAMD and
# SuiteSparse_config are found with it). Defines SuiteSparse::<Component>.
find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_config_LIBRARY NAMES suitesparseconfig)
set(_ss_required SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
set(_ss_cholmod_deps amd colamd camd ccolamd)
foreach(_dep IN LISTS _ss_cholmod_deps)
  find_library(SuiteSparse_${_dep}_LIBRARY NAMES ${_dep})
  list(APPEND _ss_required SuiteSparse_${_dep}_LIBRARY)
endforeach()
foreach(_comp IN LISTS SuiteSparse_FIND_COMPONENTS)
  string(TOLOWER ${_comp} _lib)
  find_library(SuiteSparse_${_comp}_LIBRARY NAMES ${_lib})
  if(SuiteSparse_${_comp}_LIBRARY)
    set(SuiteSparse_${_comp}_FOUND TRUE)
  endif()
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS ${_ss_required} HANDLE_COMPONENTS)
if(SuiteSparse_FOUND)
  find_package(LAPACK QUIET)
  if(NOT TARGET SuiteSparse::config)
    add_library(SuiteSparse::config UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::config PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_config_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
  endif()
  if(SuiteSparse_CHOLMOD_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
    add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
    set(_deps SuiteSparse::config)
    foreach(_dep IN LISTS _ss_cholmod_deps)
      list(APPEND _deps "${SuiteSparse_${_dep}_LIBRARY}")
    endforeach()
    set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_CHOLMOD_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${_deps}")
  endif()
  if(SuiteSparse_SPQR_FOUND AND NOT TARGET SuiteSparse::SPQR)
    add_library(SuiteSparse::SPQR UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::SPQR PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_SPQR_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "SuiteSparse::CHOLMOD")
  endif()
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
