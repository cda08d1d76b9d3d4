# The `ltlc` binary as a user runs it (exit codes, files, signals); the library
# behind it is tested in tests/pipeline.
file(GLOB LTLC_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM LTLC_CLI_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/lazy_libraries_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bdd_prime_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/small_objects_test.cpp)
ltlc_add_test(cli_tests SOURCES ${LTLC_CLI_TESTS} DEPS ltlc::frontend nlohmann_json::nlohmann_json
              LABELS e2e)
add_dependencies(cli_tests ltlc)
# The fully static `ltlc` and `ltlc-shared`, which runs what needs shared libraries
# (cli/CMakeLists.txt).
if(TARGET ltlc_shared)
  target_compile_definitions(cli_tests PRIVATE
                             LTLC_TEST_SHARED_BINARY="$<TARGET_FILE:ltlc_shared>")
  set(LTLC_DYNAMIC_EXECUTABLE ltlc_shared)
  # Its code layout (cli/hot_text.ld): the functions every translation runs are in the
  # hot section (startup_test.cpp), and under valgrind, the code pages that
  # scripts/hot_text.py's translations touch are (that script's --check).
  if(LTLC_HOT_TEXT)
    target_compile_definitions(cli_tests PRIVATE LTLC_TEST_HOT_TEXT=1)
    find_program(LTLC_VALGRIND valgrind)
    find_program(LTLC_READELF readelf)
    if(LTLC_VALGRIND AND LTLC_READELF AND Python_Interpreter_FOUND)
      add_test(NAME startup/hot_text_check
               COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/hot_text.py --check
                       --binary $<TARGET_FILE:ltlc>)
      set_tests_properties(startup/hot_text_check PROPERTIES LABELS "e2e;valgrind" TIMEOUT 600)
    endif()
  endif()
else()
  set(LTLC_DYNAMIC_EXECUTABLE ltlc)
endif()

# valgrind memcheck on the end-to-end run of the paper's example (the whole
# pipeline: compile, simulate, check), in builds without sanitizers; of the
# dynamically linked executable (the same objects as a static ltlc), since
# valgrind replaces malloc only through the dynamic loader.
# --errors-for-leak-kinds: definite and indirect leaks fail, as does any
# invalid read/write or use of uninitialised memory, except the one read of
# BuDDy's operation cache described in buddy.supp.
find_program(LTLC_VALGRIND valgrind)
if(LTLC_VALGRIND AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME valgrind/run_paper
           COMMAND sh -c "rm -rf \"$1\" && exec \"$2\" --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect --track-origins=yes --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/buddy.supp \"$3\" run -q \"$4\" -o \"$1\""
                   sh ${CMAKE_CURRENT_BINARY_DIR}/valgrind-run ${LTLC_VALGRIND}
                   $<TARGET_FILE:${LTLC_DYNAMIC_EXECUTABLE}>
                   ${PROJECT_SOURCE_DIR}/specs/loizou2004.ltlc)
  set_tests_properties(valgrind/run_paper PROPERTIES LABELS "e2e;valgrind" TIMEOUT 900)
endif()

# mpirun for the MPI sweep tests (tests/cli/sweep_mpi_test.cpp), in MPI builds.  Not
# under the sanitizers: Open MPI's own start-up allocations, which it never frees, would
# fail LeakSanitizer in every rank.
if(LTLC_MPI)
  target_compile_definitions(cli_tests PRIVATE LTLC_TEST_MPI_BUILT=1)
  if(MPIEXEC_EXECUTABLE AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
    target_compile_definitions(cli_tests PRIVATE LTLC_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endif()

# What the executable links instead of parts of its libraries (cli/CMakeLists.txt,
# ltlc_startup_objects), in builds that link them: the forwarders that load NLopt
# and METIS on first use (the executable loads neither at start-up, startup_test.cpp,
# and CHOLMOD's METIS orderings work through them, linked as in the executable:
# static SuiteSparse, no libmetis) and BuDDy's prime search (the same primes as
# BuDDy's own).
if(TARGET ltlc_startup_objects)
  target_compile_definitions(cli_tests PRIVATE LTLC_TEST_LAZY_LIBRARIES=1)
  ltlc_add_test(startup_objects_tests SOURCES lazy_libraries_test.cpp bdd_prime_test.cpp
                DEPS ltlc_startup_objects SuiteSparse::CHOLMOD)
  set_target_properties(startup_objects_tests PROPERTIES LTLC_LINK_STATIC ON
                                                         LTLC_LAZY_LIBRARIES ON)
  target_compile_definitions(startup_objects_tests PRIVATE
                             LTLC_BUDDY_SHARED_LIBRARY="${BuDDy_LIBRARY}")
endif()

# The static `ltlc`'s operator new and delete (cli/small_objects.cpp), linked as there.
if(TARGET ltlc_small_objects)
  ltlc_add_test(small_objects_tests SOURCES small_objects_test.cpp DEPS ltlc_small_objects)
endif()
