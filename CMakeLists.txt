cmake_minimum_required(VERSION 3.25)
project(ltlc VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Compile multi-robot LTL motion tasks into correct-by-construction controllers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(LTLC_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(LTLC_BUILD_BENCH "Build the benchmarks" OFF)
option(LTLC_BUILD_FUZZERS "Build the libFuzzer harnesses (clang)" OFF)
option(LTLC_WERROR "Treat warnings as errors on project code" ON)

# The Python module `ltlc` (python/, docs/python.md): on by default when pybind11, a
# Python with its headers and NumPy are found.  Debian's pybind11, NumPy and pytest are
# packages of the system interpreter, which a pyenv or virtualenv earlier on PATH would
# otherwise hide; pass -DPython_EXECUTABLE=... to build for another one.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python_FOUND AND pybind11_FOUND)
  set(LTLC_PYTHON_DEFAULT ON)
else()
  set(LTLC_PYTHON_DEFAULT OFF)
endif()
option(LTLC_PYTHON "Build the Python module ltlc (pybind11, NumPy)" ${LTLC_PYTHON_DEFAULT})

# MPI for campaigns across machines (`mpirun -np K ltlc sweep --mpi`, docs/sweep.md,
# "MPI"): on by default when an MPI C library is found (Debian: libopenmpi-dev).
# The C API from C++: not the deprecated C++ bindings (libmpi_cxx).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
option(LTLC_MPI "Build ltlc sweep's MPI distribution (Open MPI)" ${MPI_CXX_FOUND})
if(LTLC_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "LTLC_MPI=ON but no MPI library was found (Debian: libopenmpi-dev)")
endif()

# `ltlc sweep --falsify` (docs/sweep.md, "Falsification"); Debian: libnlopt-cxx-dev.
find_package(NLopt 2.7 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(BuDDy REQUIRED)
find_package(SuiteSparse REQUIRED COMPONENTS SPQR CHOLMOD)

include(LtlcWarnings)

# Start-up time: each function in a section of its own, so that the link of the
# static `ltlc` can place what a small translation runs next to each other
# (cli/hot_text.ld, docs/benchmarks.md, "Start-up: code layout").  The code is the same.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-ffunction-sections)
endif()

# One library per pipeline stage; each may use only the stages before it
# (runtime < frontend < automata < synthesis < control < pipeline; verify uses
# runtime, frontend and automata).  runtime is the header-only law runtime.
foreach(stage IN ITEMS runtime frontend automata synthesis control verify pipeline)
  add_subdirectory(${stage})
endforeach()
add_subdirectory(cli)
if(LTLC_PYTHON)
  add_subdirectory(python)
endif()

if(LTLC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LTLC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LTLC_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# ---------------------------------------------------------------------------
# Installation: the ltlc executable, the libraries and their headers, and a
# CMake package (find_package(ltlc CONFIG) + ltlc_generate()).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(LTLC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ltlc)
set(LTLC_EXPORTED_TARGETS ltlc)
foreach(stage IN ITEMS runtime frontend automata synthesis control verify pipeline)
  list(APPEND LTLC_EXPORTED_TARGETS ltlc_${stage})
  install(DIRECTORY ${stage}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ltlc/${stage}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(TARGETS ${LTLC_EXPORTED_TARGETS} EXPORT ltlcTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT ltlcTargets NAMESPACE ltlc:: DESTINATION ${LTLC_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/ltlcConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/ltlcConfig.cmake INSTALL_DESTINATION ${LTLC_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ltlcConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ltlcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ltlcConfigVersion.cmake
              cmake/FindBuDDy.cmake cmake/FindSuiteSparse.cmake cmake/LtlcGenerate.cmake
        DESTINATION ${LTLC_INSTALL_CMAKEDIR})
