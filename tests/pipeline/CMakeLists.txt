file(GLOB LTLC_PIPELINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
ltlc_add_test(pipeline_tests SOURCES ${LTLC_PIPELINE_TESTS}
              DEPS ltlc::pipeline ZLIB::ZLIB Threads::Threads LABELS e2e)
