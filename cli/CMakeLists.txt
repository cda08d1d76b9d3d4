configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/cli/version.h @ONLY)
file(GLOB LTLC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The `ltlc` executable: one subcommand per stage, each parsing its options,
# calling the pipeline library (ltlc::pipeline) and printing or writing.
add_executable(ltlc ${LTLC_CLI_SOURCES})
target_include_directories(ltlc PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(ltlc PRIVATE ltlc::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
ltlc_set_warnings(ltlc)
if(LTLC_MPI)
  target_link_libraries(ltlc PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ltlc PRIVATE LTLC_HAVE_MPI=1)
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
