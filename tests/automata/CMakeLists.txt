file(GLOB LTLC_AUTOMATA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlc_add_test(automata_tests SOURCES ${LTLC_AUTOMATA_TESTS} DEPS ltlc::automata ltlc::frontend)
