configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/cli/version.h @ONLY)
file(GLOB LTLC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LTLC_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi_module.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/lazy_libraries.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bdd_prime.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/small_objects.cpp)
# The `ltlc` executable: one subcommand per stage, each parsing its options,
# calling the pipeline library (ltlc::pipeline) and printing or writing.  Its
# objects are a library of their own, which the statically linked `ltlc` and
# `ltlc-shared` (below) both link.
add_library(ltlc_cli OBJECT ${LTLC_CLI_SOURCES})
# Start-up time: CLI11 is header-only, and every translation unit that includes
# it constructs its own copies of CLI11's predefined validators (CLI::ExistingFile,
# CLI::PositiveNumber, ...) before main, 4.7 k instructions and a few written pages
# in each of the 16 files here.  One unity translation unit constructs them once.
set_target_properties(ltlc_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH
                                          UNITY_BUILD_BATCH_SIZE 0)
target_include_directories(ltlc_cli PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(ltlc_cli PUBLIC ltlc::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
ltlc_set_warnings(ltlc_cli)
add_executable(ltlc)
target_link_libraries(ltlc PRIVATE ltlc_cli)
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
  add_dependencies(ltlc_cli ltlc_mpi)
  target_link_libraries(ltlc_cli PUBLIC ${CMAKE_DL_LIBS})
  target_compile_definitions(ltlc_cli PRIVATE LTLC_HAVE_MPI=1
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
    # NLopt (`sweep --falsify`) and METIS (CHOLMOD's METIS ordering, which SPQR's
    # default never asks for), which Debian ships only as shared libraries, are
    # loaded on first use by forwarders (cli/lazy_libraries.cpp): as DT_NEEDED
    # entries the loader mapped and relocated them in every process, 0.21 M
    # instructions and ~20 page faults.  BuDDy's prime search, which sizing its
    # tables at start-up spent 97 k instructions on, is replaced by an exact and
    # cheaper one (cli/bdd_prime.cpp).  Both are an object library so that
    # tests/cli links them the same way (startup_objects_tests).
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
    # A fully static executable (no program interpreter, not position-independent)
    # needs the C library's archive; Debian's libc6-dev has it.
    include(CheckLinkerFlag)
    check_linker_flag(CXX "-static" LTLC_HAVE_STATIC_LIBC)
    option(LTLC_FULLY_STATIC_EXECUTABLE
           "Link ltlc without shared libraries (and ltlc-shared for what needs them)"
           ${LTLC_HAVE_STATIC_LIBC})
    if(LTLC_FULLY_STATIC_EXECUTABLE)
      # Start-up time: a small translation was two thirds process start, and
      # most of that page faults (docs/benchmarks.md, "Start-up").  Linked
      # statically and at a fixed address, `ltlc` needs no dynamic loader, maps
      # no libc.so and libm.so and has nothing to relocate: `ltlc translate -f p`
      # takes 121 page faults instead of 160.  A static program cannot load
      # NLopt or the MPI module, though: their thread-local storage needs the
      # dynamic loader (dlopen from a static glibc program loads a second libc,
      # and NLopt's first thread-local access crashed).  `sweep --falsify` and
      # `sweep --mpi` therefore replace the process with `ltlc-shared`
      # (cli/common.cpp, exec_shared_executable): the same objects linked as the
      # executable was before, next to `ltlc` in the build tree and in
      # <libdir>/ltlc once installed.  The linker warns that the static
      # executable calls dlopen (the METIS forwarders, which SPQR's default
      # ordering never reaches, and the paths that run in ltlc-shared).
      set_target_properties(ltlc PROPERTIES LTLC_LINK_STATIC ON LTLC_LAZY_LIBRARIES ON)
      target_link_options(ltlc PRIVATE -static -no-pie)
      # Start-up time: the code that small translations run, in one output section
      # (.text.ltlc_hot) before .text, in the order it first runs; it was spread over
      # 265 pages of the text, and on the machines measured a page's first touch is
      # most of what a small process costs (docs/benchmarks.md, "Start-up: code
      # layout").  hot_text.ld is an INSERT script (the default one still applies),
      # generated by scripts/hot_text.py from the link map written here and runs
      # under valgrind; ctest startup/hot_text_check fails when it no longer covers what
      # runs.  A section it names that no longer exists is ignored.
      option(LTLC_HOT_TEXT "Link ltlc with cli/hot_text.ld (code layout for start-up)" ON)
      target_link_options(ltlc PRIVATE -Wl,-Map,${CMAKE_CURRENT_BINARY_DIR}/ltlc.map)
      if(LTLC_HOT_TEXT)
        target_link_options(ltlc PRIVATE -Wl,-T,${CMAKE_CURRENT_SOURCE_DIR}/hot_text.ld)
        set_property(TARGET ltlc APPEND PROPERTY LINK_DEPENDS
                     ${CMAKE_CURRENT_SOURCE_DIR}/hot_text.ld)
      endif()
      target_link_libraries(ltlc PRIVATE ltlc_startup_objects)
      # Small objects from per-thread free lists (cli/small_objects.cpp), in `ltlc` only.
      add_library(ltlc_small_objects OBJECT small_objects.cpp)
      ltlc_set_warnings(ltlc_small_objects)
      target_link_libraries(ltlc PRIVATE ltlc_small_objects)
      add_executable(ltlc_shared)
      set_target_properties(ltlc_shared PROPERTIES OUTPUT_NAME ltlc-shared)
      target_link_libraries(ltlc_shared PRIVATE ltlc_cli)
      add_dependencies(ltlc ltlc_shared)
      install(TARGETS ltlc_shared RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/ltlc)
      file(RELATIVE_PATH _shared_rel ${CMAKE_INSTALL_FULL_BINDIR}
           ${CMAKE_INSTALL_FULL_LIBDIR}/ltlc/ltlc-shared)
      target_compile_definitions(ltlc_cli PRIVATE LTLC_SHARED_EXECUTABLE_RELPATH="${_shared_rel}")
      set(_ltlc_dynamic ltlc_shared)
    else()
      set(_ltlc_dynamic ltlc)
    endif()
    # The executable that links libc and libm as shared libraries (the static
    # archives of everything else): position-independent, with its 4 600
    # relative relocations as DT_RELR (a bitmap, binutils >= 2.38 and glibc >=
    # 2.36) instead of 24-byte RELA entries: .rela.dyn shrinks from 111 KB to
    # 1 KB and the loader applies them in 22 k fewer instructions.
    set_target_properties(${_ltlc_dynamic} PROPERTIES LTLC_LINK_STATIC ON LTLC_LAZY_LIBRARIES ON)
    target_link_options(${_ltlc_dynamic} PRIVATE -static-libstdc++ -static-libgcc)
    check_linker_flag(CXX "-Wl,-z,pack-relative-relocs" LTLC_HAVE_PACK_RELATIVE_RELOCS)
    if(LTLC_HAVE_PACK_RELATIVE_RELOCS)
      target_link_options(${_ltlc_dynamic} PRIVATE -Wl,-z,pack-relative-relocs)
    endif()
    target_link_libraries(${_ltlc_dynamic} PRIVATE ltlc_startup_objects)
  else()
    message(STATUS "ltlc: static archives of SuiteSparse/LAPACK/BLAS/libgfortran/BuDDy "
                   "not all found; the ltlc executable links shared libraries (slower start-up)")
  endif()
endif()
