configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/cli/version.h @ONLY)
file(GLOB LTLC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LTLC_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi_module.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/lazy_libraries.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bdd_prime.cpp)
# The `ltlc` executable: one subcommand per stage, each parsing its options,
# calling the pipeline library (ltlc::pipeline) and printing or writing.
add_executable(ltlc ${LTLC_CLI_SOURCES})
# Start-up time: CLI11 is header-only, and every translation unit that includes
# it constructs its own copies of CLI11's predefined validators (CLI::ExistingFile,
# CLI::PositiveNumber, ...) before main, 4.7 k instructions and a few written pages
# in each of the 16 files here.  One unity translation unit constructs them once.
set_target_properties(ltlc PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH
                                      UNITY_BUILD_BATCH_SIZE 0)
target_include_directories(ltlc PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(ltlc PRIVATE ltlc::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
ltlc_set_warnings(ltlc)
include(GNUInstallDirs)
if(LTLC_MPI)
  # MPI lives in a module that `ltlc sweep --mpi` loads (cli/mpi_transport.h): linked
  # into the executable, libmpi and its dependencies cost every process ~4 ms of
  # start-up.  The module sits next to the executable in the build tree and in
  # <libdir>/ltlc once installed.
  add_library(ltlc_mpi MODULE mpi_module.cpp)
  set_target_properties(ltlc_mpi PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                                            ${CMAKE_CURRENT_BINARY_DIR})
  target_include_directories(ltlc_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(ltlc_mpi PRIVATE MPI::MPI_CXX)
  ltlc_set_warnings(ltlc_mpi)
  install(TARGETS ltlc_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ltlc)
  file(RELATIVE_PATH _mpi_module_rel ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR}/ltlc/ltlc_mpi.so)
  add_dependencies(ltlc ltlc_mpi)
  target_link_libraries(ltlc PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(ltlc PRIVATE LTLC_HAVE_MPI=1
                                          LTLC_MPI_MODULE_RELPATH="${_mpi_module_rel}")
endif()
# Start-up time: `ltlc translate -f p` is mostly process start, and the shared
# libraries (SuiteSparse, LAPACK, libgfortran, libstdc++, BuDDy) cost ~4 of
# its ~5 ms, in the dynamic loader and their initialisers.  The executable
# links their static archives when they all exist (cmake/FindSuiteSparse.cmake,
# cmake/FindBuDDy.cmake); sanitizer builds keep the shared libraries, which
# the sanitizer runtimes expect.
# ltlc_soname_of_file(<out> <file> <fallback>): the DT_SONAME of a shared library
# (what the dynamic loader and dlopen look it up by), or <fallback>.
function(ltlc_soname_of_file out file fallback)
  set(_soname "${fallback}")
  if(CMAKE_OBJDUMP)
    execute_process(COMMAND ${CMAKE_OBJDUMP} -p "${file}" OUTPUT_VARIABLE _dump ERROR_QUIET)
    if(_dump MATCHES "SONAME +([^ \n]+)")
      set(_soname "${CMAKE_MATCH_1}")
    endif()
  endif()
  set(${out} "${_soname}" PARENT_SCOPE)
endfunction()
# ltlc_soname(<out> <imported target>): the same for an imported library target.
function(ltlc_soname out target)
  get_target_property(_file ${target} LOCATION)
  get_filename_component(_name "${_file}" NAME)
  ltlc_soname_of_file(_soname "${_file}" "${_name}")
  set(${out} "${_soname}" PARENT_SCOPE)
endfunction()
option(LTLC_STATIC_EXECUTABLE "Link the ltlc executable's third-party libraries statically" ON)
if(LTLC_STATIC_EXECUTABLE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  if(SuiteSparse_STATIC_FOUND AND BuDDy_STATIC_LIBRARY)
    set_target_properties(ltlc PROPERTIES LTLC_LINK_STATIC ON)
    target_link_options(ltlc PRIVATE -static-libstdc++ -static-libgcc)
    # The 4 600 relative relocations of the position-independent executable as
    # DT_RELR (a bitmap, binutils >= 2.38 and glibc >= 2.36) instead of 24-byte
    # RELA entries: .rela.dyn shrinks from 111 KB to 1 KB and the loader applies
    # them in 22 k fewer instructions.
    include(CheckLinkerFlag)
    check_linker_flag(CXX "-Wl,-z,pack-relative-relocs" LTLC_HAVE_PACK_RELATIVE_RELOCS)
    if(LTLC_HAVE_PACK_RELATIVE_RELOCS)
      target_link_options(ltlc PRIVATE -Wl,-z,pack-relative-relocs)
    endif()
    # What is left of the loader's work is libc, libm and the two libraries
    # Debian ships only shared, NLopt (`sweep --falsify`) and METIS (CHOLMOD's
    # METIS ordering, which SPQR's default never asks for): the executable
    # links forwarders that load them on first use (cli/lazy_libraries.cpp),
    # 0.21 M instructions and ~20 page faults less per process.
    # BuDDy's prime search, which sizing its tables at start-up spent 97 k
    # instructions on, is replaced by an exact and cheaper one (cli/bdd_prime.cpp).
    # Both are an object library so that tests/cli links them the same way
    # (startup_objects_tests).
    add_library(ltlc_startup_objects OBJECT lazy_libraries.cpp bdd_prime.cpp)
    ltlc_soname(_nlopt_soname NLopt::nlopt)
    get_filename_component(_metis_soname "${SuiteSparse_metis_LIBRARY}" NAME)
    ltlc_soname_of_file(_metis_soname "${SuiteSparse_metis_LIBRARY}" "${_metis_soname}")
    target_compile_definitions(ltlc_startup_objects PRIVATE LTLC_NLOPT_SONAME="${_nlopt_soname}"
                                                           LTLC_METIS_SONAME="${_metis_soname}")
    target_include_directories(ltlc_startup_objects PRIVATE
                               $<TARGET_PROPERTY:NLopt::nlopt,INTERFACE_INCLUDE_DIRECTORIES>)
    target_link_libraries(ltlc_startup_objects INTERFACE ${CMAKE_DL_LIBS})
    ltlc_set_warnings(ltlc_startup_objects)
    set_target_properties(ltlc PROPERTIES LTLC_LAZY_LIBRARIES ON)
    target_link_libraries(ltlc PRIVATE ltlc_startup_objects)
  else()
    message(STATUS "ltlc: static archives of SuiteSparse/LAPACK/BLAS/libgfortran/BuDDy "
                   "not all found; the ltlc executable links shared libraries (slower start-up)")
  endif()
endif()
