configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/cli/version.h @ONLY)
file(GLOB LTLC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LTLC_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi_module.cpp)
# The `ltlc` executable: one subcommand per stage, each parsing its options,
# calling the pipeline library (ltlc::pipeline) and printing or writing.
add_executable(ltlc ${LTLC_CLI_SOURCES})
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
option(LTLC_STATIC_EXECUTABLE "Link the ltlc executable's third-party libraries statically" ON)
if(LTLC_STATIC_EXECUTABLE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  if(SuiteSparse_STATIC_FOUND AND BuDDy_STATIC_LIBRARY)
    set_target_properties(ltlc PROPERTIES LTLC_LINK_STATIC ON)
    target_link_options(ltlc PRIVATE -static-libstdc++ -static-libgcc)
  else()
    message(STATUS "ltlc: static archives of SuiteSparse/LAPACK/BLAS/libgfortran/BuDDy "
                   "not all found; the ltlc executable links shared libraries (slower start-up)")
  endif()
endif()
