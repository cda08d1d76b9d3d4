file(GLOB LTLC_FRONTEND_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlc_add_test(frontend_tests SOURCES ${LTLC_FRONTEND_TESTS} DEPS ltlc::frontend nlohmann_json::nlohmann_json)
