file(GLOB LTLC_CONTROL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlc_add_test(control_tests SOURCES ${LTLC_CONTROL_TEST_SOURCES} DEPS ltlc::control LABELS unit)

# Measurement tool behind docs/control.md (printed vs normalised); not a test, not in CI.
add_executable(control_nf_measure nf_measure.cpp)
target_link_libraries(control_nf_measure PRIVATE ltlc::control)
target_include_directories(control_nf_measure PRIVATE ${PROJECT_SOURCE_DIR})
ltlc_set_warnings(control_nf_measure)
