configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/cli/version.h @ONLY)
file(GLOB LTLC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The `ltlc` executable: one subcommand per stage, each parsing its options,
# calling the pipeline library (ltlc::pipeline) and printing or writing.
add_executable(ltlc ${LTLC_CLI_SOURCES})
target_include_directories(ltlc PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(ltlc PRIVATE ltlc::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
ltlc_set_warnings(ltlc)
