file(GLOB LTLC_AUTOMATA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ltlc_add_library(automata
  SOURCES ${LTLC_AUTOMATA_SOURCES}
  DEPS ltlc::frontend BuDDy::BuDDy
  # Boost.Graph's algorithms are header-only; the compiled library (its GraphViz
  # and GraphML readers) is not used, and as a shared library it could not be
  # linked into the static `ltlc` (cli/CMakeLists.txt).
  PRIVATE_DEPS Boost::headers nlohmann_json::nlohmann_json)
