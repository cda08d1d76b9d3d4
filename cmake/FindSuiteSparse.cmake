# FindSuiteSparse: SuiteSparse 5.12 (Debian 12) ships no CMake config.
# Components: SPQR CHOLMOD (CHOLMOD's dependencies AMD COLAMD CAMD CCOLAMD and
# SuiteSparse_config are found with it). Defines SuiteSparse::<Component> and
# SuiteSparse::LAPACK (LAPACK/BLAS, which SPQR calls).
#
# Targets whose LTLC_LINK_STATIC property is true (the `ltlc` executable, see
# cli/CMakeLists.txt) get the static archives instead, with LAPACK, BLAS and
# the GCC runtimes they need (libgfortran, libquadmath, libgomp), when all of
# them exist (SuiteSparse_STATIC_FOUND): loading the shared libraries and the
# libstdc++ they pull in cost ~3 ms of every process start.  METIS has no
# archive on Debian and stays shared (a small C library).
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

# The static variant: every archive, or none.
set(SuiteSparse_STATIC_FOUND TRUE)
set(_ss_static_names spqr cholmod ccolamd camd colamd amd suitesparseconfig lapack blas)
foreach(_lib IN LISTS _ss_static_names)
  find_library(SuiteSparse_${_lib}_STATIC NAMES lib${_lib}.a)
  mark_as_advanced(SuiteSparse_${_lib}_STATIC)
  if(NOT SuiteSparse_${_lib}_STATIC)
    set(SuiteSparse_STATIC_FOUND FALSE)
  endif()
endforeach()
foreach(_rt gfortran quadmath gomp)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${_rt}.a
                  OUTPUT_VARIABLE SuiteSparse_${_rt}_STATIC OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(NOT IS_ABSOLUTE "${SuiteSparse_${_rt}_STATIC}" OR NOT EXISTS "${SuiteSparse_${_rt}_STATIC}")
    set(SuiteSparse_STATIC_FOUND FALSE)
  endif()
endforeach()
# Debian ships no libmetis.so link (libmetis-dev is not a dependency): the soname.
find_library(SuiteSparse_metis_LIBRARY NAMES metis libmetis.so.5)
mark_as_advanced(SuiteSparse_metis_LIBRARY)
if(NOT SuiteSparse_metis_LIBRARY)
  set(SuiteSparse_STATIC_FOUND FALSE)
endif()

if(SuiteSparse_FOUND)
  find_package(LAPACK QUIET)
  find_package(Threads QUIET)
  set(_ss_static "$<BOOL:$<TARGET_PROPERTY:LTLC_LINK_STATIC>>")
  # _ss_items(<out> SHARED items... STATIC items...): one generator
  # expression per item, so that lists stay lists.
  function(_ss_items out)
    cmake_parse_arguments(ARG "" "" "SHARED;STATIC" ${ARGN})
    set(items)
    if(NOT SuiteSparse_STATIC_FOUND)
      set(${out} ${ARG_SHARED} PARENT_SCOPE)
      return()
    endif()
    foreach(i IN LISTS ARG_SHARED)
      list(APPEND items "$<$<NOT:${_ss_static}>:${i}>")
    endforeach()
    foreach(i IN LISTS ARG_STATIC)
      list(APPEND items "$<${_ss_static}:${i}>")
    endforeach()
    set(${out} ${items} PARENT_SCOPE)
  endfunction()
  if(NOT TARGET SuiteSparse::config)
    add_library(SuiteSparse::config INTERFACE IMPORTED)
    _ss_items(_link SHARED "${SuiteSparse_config_LIBRARY}"
                    STATIC "${SuiteSparse_suitesparseconfig_STATIC}")
    set_target_properties(SuiteSparse::config PROPERTIES
        INTERFACE_LINK_LIBRARIES "${_link}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
  endif()
  # METIS, unless the target links forwarders that load it on first use
  # (LTLC_LAZY_LIBRARIES, cli/lazy_libraries.cpp).
  set(_ss_metis
      "$<$<NOT:$<BOOL:$<TARGET_PROPERTY:LTLC_LAZY_LIBRARIES>>>:${SuiteSparse_metis_LIBRARY}>")
  if(NOT TARGET SuiteSparse::LAPACK)
    add_library(SuiteSparse::LAPACK INTERFACE IMPORTED)
    _ss_items(_link SHARED ${LAPACK_LIBRARIES}
                    STATIC "${SuiteSparse_lapack_STATIC}" "${SuiteSparse_blas_STATIC}"
                           "${SuiteSparse_gfortran_STATIC}" "${SuiteSparse_quadmath_STATIC}"
                           "${SuiteSparse_gomp_STATIC}" "${_ss_metis}"
                           Threads::Threads m)
    set_target_properties(SuiteSparse::LAPACK PROPERTIES INTERFACE_LINK_LIBRARIES "${_link}")
  endif()
  if(SuiteSparse_CHOLMOD_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
    add_library(SuiteSparse::CHOLMOD INTERFACE IMPORTED)
    set(_shared "${SuiteSparse_CHOLMOD_LIBRARY}")
    foreach(_dep IN LISTS _ss_cholmod_deps)
      list(APPEND _shared "${SuiteSparse_${_dep}_LIBRARY}")
    endforeach()
    _ss_items(_link SHARED ${_shared}
                    STATIC "${SuiteSparse_cholmod_STATIC}" "${SuiteSparse_ccolamd_STATIC}"
                           "${SuiteSparse_camd_STATIC}" "${SuiteSparse_colamd_STATIC}"
                           "${SuiteSparse_amd_STATIC}")
    set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${_link};SuiteSparse::config;SuiteSparse::LAPACK")
  endif()
  if(SuiteSparse_SPQR_FOUND AND NOT TARGET SuiteSparse::SPQR)
    add_library(SuiteSparse::SPQR INTERFACE IMPORTED)
    _ss_items(_link SHARED "${SuiteSparse_SPQR_LIBRARY}" STATIC "${SuiteSparse_spqr_STATIC}")
    set_target_properties(SuiteSparse::SPQR PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${_link};SuiteSparse::CHOLMOD")
  endif()
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
