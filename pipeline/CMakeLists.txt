file(GLOB LTLC_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The whole pipeline as library calls, above synthesis and control: spec -> compiled task
# -> closed-loop run -> verdicts, and the artifact writers (docs/architecture.md).
ltlc_add_library(pipeline
  SOURCES ${LTLC_PIPELINE_SOURCES}
  DEPS ltlc::frontend ltlc::automata ltlc::synthesis ltlc::control ltlc::verify
  PRIVATE_DEPS nlohmann_json::nlohmann_json
               # The ltlc executable links forwarders that load NLopt on first use
               # instead (cli/lazy_libraries.cpp).
               $<$<NOT:$<BOOL:$<TARGET_PROPERTY:LTLC_LAZY_LIBRARIES>>>:NLopt::nlopt>)
# nlopt.hpp, for every consumer (the link above depends on the consumer).
target_include_directories(ltlc_pipeline PRIVATE
                           $<TARGET_PROPERTY:NLopt::nlopt,INTERFACE_INCLUDE_DIRECTORIES>)
