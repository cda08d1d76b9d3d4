# libFuzzer harnesses. With LTLC_BUILD_FUZZERS (the `fuzz` preset, clang) they
# are fuzzers run by scripts/fuzz.sh; in the ordinary build each harness is
# linked with a replay driver and run over its kept inputs in
# tests/fuzz/corpus/<harness>/ (crash and timeout regressions), as ctest tests.
file(GLOB LTLC_FUZZ_HARNESSES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src IN LISTS LTLC_FUZZ_HARNESSES)
  get_filename_component(name ${src} NAME_WE)
  if(LTLC_BUILD_FUZZERS)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(NOT EXISTS ${corpus})
      continue()
    endif()
    set(name ${name}_replay)
    add_executable(${name} ${src} replay_main.cpp)
    add_test(NAME fuzz_regressions/${name} COMMAND ${name} ${corpus})
    set_tests_properties(fuzz_regressions/${name} PROPERTIES LABELS unit TIMEOUT 120)
  endif()
  target_link_libraries(${name} PRIVATE ltlc::frontend ltlc::automata ltlc::synthesis
                        ltlc::control ltlc::verify)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  ltlc_set_warnings(${name})
endforeach()
