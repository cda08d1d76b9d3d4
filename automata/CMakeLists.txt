file(GLOB LTLC_AUTOMATA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ltlc_add_library(automata
  SOURCES ${LTLC_AUTOMATA_SOURCES}
  DEPS ltlc::frontend BuDDy::BuDDy
  PRIVATE_DEPS Boost::graph nlohmann_json::nlohmann_json)
