file(GLOB LTLC_AUTOMATA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlc_add_test(automata_tests SOURCES ${LTLC_AUTOMATA_TESTS} DEPS ltlc::automata ltlc::frontend
              Boost::graph)

# Opt-in peer comparison with spin's never claims (ctest label `peer`):
# configure with -DLTLC_PEER_TESTS=ON; registered only if spin is installed
# (bench/automata.sh installs it).  Run with `ctest -L peer`.
option(LTLC_PEER_TESTS "Build the tests that compare with spin (needs spin)" OFF)
if(LTLC_PEER_TESTS)
  find_program(LTLC_SPIN_PROGRAM spin)
  if(LTLC_SPIN_PROGRAM)
    ltlc_add_test(automata_peer_tests SOURCES spin_peer.cpp DEPS ltlc::automata ltlc::frontend
                  LABELS peer)
    target_compile_definitions(automata_peer_tests PRIVATE LTLC_SPIN="${LTLC_SPIN_PROGRAM}")
  else()
    message(STATUS "LTLC_PEER_TESTS: spin not found, peer tests not registered")
  endif()
endif()

# Translations from a tiny BuDDy node table equal those from the default one
# (tests/automata/small_bdd_table.sh), and the table really starts at the
# size asked for (BddTable.StartsAtTheSizeAskedFor, which runs only with the
# variable set).
add_test(NAME automata/small_bdd_table
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/small_bdd_table.sh $<TARGET_FILE:ltlc>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/small_bdd_table)
set_tests_properties(automata/small_bdd_table PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME automata/bdd_initial_table
         COMMAND automata_tests --gtest_filter=BddTable.StartsAtTheSizeAskedFor)
set_tests_properties(automata/bdd_initial_table PROPERTIES LABELS unit
                     ENVIRONMENT LTLC_BDD_INITIAL_NODES=131)
