file(GLOB LTLC_VERIFY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlc_add_test(verify_tests
  SOURCES ${LTLC_VERIFY_TEST_SOURCES}
  DEPS ltlc::verify ltlc::automata ltlc::frontend nlohmann_json::nlohmann_json
  LABELS unit)
