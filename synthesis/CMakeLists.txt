file(GLOB LTLC_SYNTHESIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The runtime files ltlc codegen embeds verbatim (synthesis/codegen_embedded.h).
set(LTLC_EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/codegen_embedded.cpp)
set(LTLC_EMBEDDED_FILES
    runtime_header_text=${PROJECT_SOURCE_DIR}/runtime/ltlc_runtime.h
    task_api_text=${PROJECT_SOURCE_DIR}/runtime/ltlc_task_api.inc
    selftest_text=${PROJECT_SOURCE_DIR}/runtime/ltlc_selftest.inc)
set(LTLC_EMBEDDED_DEPENDS)
foreach(item IN LISTS LTLC_EMBEDDED_FILES)
  string(REGEX REPLACE "^[^=]*=" "" path "${item}")
  list(APPEND LTLC_EMBEDDED_DEPENDS ${path})
endforeach()
add_custom_command(
  OUTPUT ${LTLC_EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${LTLC_EMBEDDED_CPP} "-DFILES=${LTLC_EMBEDDED_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/LtlcEmbed.cmake
  DEPENDS ${LTLC_EMBEDDED_DEPENDS} ${PROJECT_SOURCE_DIR}/cmake/LtlcEmbed.cmake
  COMMENT "Embedding the ltlc runtime for codegen"
  VERBATIM)
ltlc_add_library(synthesis
  SOURCES ${LTLC_SYNTHESIS_SOURCES} ${LTLC_EMBEDDED_CPP}
  DEPS ltlc::automata ltlc::runtime
  # Boost.Graph's algorithms are header-only; the compiled library (its GraphViz
  # and GraphML readers) is not used, and as a shared library it could not be
  # linked into the static `ltlc` (cli/CMakeLists.txt).
  PRIVATE_DEPS Boost::headers nlohmann_json::nlohmann_json)
