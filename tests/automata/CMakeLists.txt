file(GLOB LTLC_AUTOMATA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlc_add_test(automata_tests SOURCES ${LTLC_AUTOMATA_TESTS} DEPS ltlc::automata ltlc::frontend)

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
