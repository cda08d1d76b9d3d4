file(GLOB LTLC_SYNTHESIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ltlc_add_library(synthesis
  SOURCES ${LTLC_SYNTHESIS_SOURCES}
  DEPS ltlc::automata ltlc::runtime
  PRIVATE_DEPS Boost::graph nlohmann_json::nlohmann_json)
