file(GLOB LTLC_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ltlc_add_library(verify
  SOURCES ${LTLC_VERIFY_SOURCES}
  DEPS ltlc::frontend ltlc::automata
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
