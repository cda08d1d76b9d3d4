find_package(GTest REQUIRED)
include(GoogleTest)

# ltlc_add_test(<name> SOURCES ... DEPS ... [LABELS ...]): one gtest executable.
function(ltlc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_SOURCES)
    return()  # a folder whose tests are not written yet
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
      LTLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      LTLC_BINARY="$<TARGET_FILE:ltlc>")
  ltlc_set_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(stage IN ITEMS runtime frontend automata synthesis control verify pipeline cli codegen)
  add_subdirectory(${stage})
endforeach()
# The Python module's pytest suite (label python), with the module.
if(LTLC_PYTHON)
  add_subdirectory(python)
endif()
# tests/fuzz replay: the kept fuzzing inputs as regression tests (the
# fuzzers themselves are built by the top level with LTLC_BUILD_FUZZERS).
if(NOT LTLC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
add_subdirectory(golden)
