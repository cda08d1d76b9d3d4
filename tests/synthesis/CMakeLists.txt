file(GLOB LTLC_SYNTHESIS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlc_add_test(synthesis_tests SOURCES ${LTLC_SYNTHESIS_TEST_SOURCES}
              DEPS ltlc::synthesis nlohmann_json::nlohmann_json LABELS unit)
