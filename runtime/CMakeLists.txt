# The runtime of the laws (runtime/ltlc_runtime.h): header-only C++17, no dependencies.
# control/ instantiates it, `ltlc codegen` embeds it verbatim in every generated header.
add_library(ltlc_runtime INTERFACE)
add_library(ltlc::runtime ALIAS ltlc_runtime)
target_include_directories(ltlc_runtime INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include/ltlc>)
set_target_properties(ltlc_runtime PROPERTIES EXPORT_NAME runtime)
