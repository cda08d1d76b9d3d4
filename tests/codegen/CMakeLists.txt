# Tests of `ltlc codegen` (docs/codegen.md):
#  * codegen_tests (gtest): for every realizable spec of specs/ and of
#    tests/codegen/specs/, the header is generated at build time and compiled
#    into this executable together with ltlc's libraries, and compared in
#    process (step, Controller, φ/∇φ, β, u, fading, secondary laws, observers,
#    a replay of the `ltlc simulate` closed loop, an RK4 closed loop); goldens
#    of the paper's header; determinism; SHA-256 vectors.
#  * codegen_compile_<spec>_<compiler>_<std> (label codegen-compile): the
#    generated header and self test built with the strict embedded flags under
#    g++/clang++ at C++17/C++20, then run.
#  * codegen_install_consumer (label install): cmake --install into a staging
#    prefix, then configure, build and run examples/consumer against it.
file(GLOB LTLC_CODEGEN_SPECS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/specs/*.ltlc
     ${CMAKE_CURRENT_SOURCE_DIR}/specs/*.ltlc)
# Specs that are not realizable (`ltlc codegen` answers 1); tested separately.
set(LTLC_CODEGEN_UNREALIZABLE refine_needed)
# The closed-loop comparisons are the slow part: short horizons are enough.
set(LTLC_CODEGEN_REPLAY_HORIZON 8)
set(LTLC_CODEGEN_RK4_HORIZON 3)

set(codegen_sources ${CMAKE_CURRENT_SOURCE_DIR}/codegen_test.cpp)
set(codegen_compile_jobs)
# Variants: <stem>|<suffix>|<Policy enumerator>|<extra codegen options>.
set(codegen_variants)
foreach(spec IN LISTS LTLC_CODEGEN_SPECS)
  get_filename_component(stem ${spec} NAME_WE)
  if(NOT stem IN_LIST LTLC_CODEGEN_UNREALIZABLE)
    list(APPEND codegen_variants "${spec}|${stem}||FewestFirst|--policy=fewest-first")
  endif()
endforeach()
# The sticky policy and the no-lookahead option on two specs.
list(APPEND codegen_variants
     "${PROJECT_SOURCE_DIR}/specs/loizou2004.ltlc|loizou2004|_sticky|Sticky|--policy=sticky"
     "${PROJECT_SOURCE_DIR}/specs/timer3.ltlc|timer3|_sticky_nolook|Sticky|--policy=sticky,--no-lookahead")
foreach(variant IN LISTS codegen_variants)
  string(REPLACE "|" ";" parts "${variant}")
  list(GET parts 0 spec)
  list(GET parts 1 stem)
  list(GET parts 2 suffix)
  list(GET parts 3 POLICY)
  list(GET parts 4 extra)
  string(REPLACE "," ";" extra "${extra}")
  if(NOT EXISTS ${spec})
    continue()
  endif()
  string(MAKE_C_IDENTIFIER ${stem}${suffix} ID)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen/${stem}${suffix})
  add_custom_command(
    OUTPUT ${gen}/${stem}_controller.h ${gen}/${stem}_selftest.cpp
    COMMAND ltlc codegen ${spec} -o ${gen} --namespace cg_${ID} --selftest ${extra}
    DEPENDS ltlc ${spec}
    COMMENT "ltlc codegen ${stem}${suffix}"
    VERBATIM)
  set(NS cg_${ID})
  set(STEM ${stem})
  set(SPEC ${spec})
  set(HEADER ${gen}/${stem}_controller.h)
  set(OPTIONS "${extra}")
  # A spec with unicycles gets the (v, ω) comparisons (docs/codegen.md, "Unicycle robots").
  file(STRINGS ${spec} unicycle_lines REGEX "dynamics[ \t]+unicycle")
  if(unicycle_lines)
    set(UNICYCLES 1)
  else()
    set(UNICYCLES 0)
  endif()
  set(REPLAY_HORIZON ${LTLC_CODEGEN_REPLAY_HORIZON})
  set(RK4_HORIZON ${LTLC_CODEGEN_RK4_HORIZON})
  configure_file(spec_test.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/${ID}_spec_test.cpp @ONLY)
  set_source_files_properties(${gen}/${stem}_selftest.cpp PROPERTIES HEADER_FILE_ONLY ON)
  list(APPEND codegen_sources ${CMAKE_CURRENT_BINARY_DIR}/${ID}_spec_test.cpp
       ${gen}/${stem}_controller.h ${gen}/${stem}_selftest.cpp)
  list(APPEND codegen_compile_jobs "${stem}|${ID}|${gen}")
endforeach()

# A task with more than 64 observations and controllers (the header's Bits is
# runtime::WideBits): wide_test.cpp in codegen_tests, and the compile matrix with its self
# test.  Its horizon-long closed loop is compared there, not by the spec template above.
set(wide_spec ${CMAKE_CURRENT_SOURCE_DIR}/wide/chain128.ltlc)
set(wide_gen ${CMAKE_CURRENT_BINARY_DIR}/gen/chain128)
add_custom_command(
  OUTPUT ${wide_gen}/chain128_controller.h ${wide_gen}/chain128_selftest.cpp
  COMMAND ltlc codegen ${wide_spec} -o ${wide_gen} --namespace cg_chain128 --selftest
  DEPENDS ltlc ${wide_spec}
  COMMENT "ltlc codegen chain128"
  VERBATIM)
set_source_files_properties(${wide_gen}/chain128_selftest.cpp PROPERTIES HEADER_FILE_ONLY ON)
list(APPEND codegen_sources ${CMAKE_CURRENT_SOURCE_DIR}/wide_test.cpp
     ${wide_gen}/chain128_controller.h ${wide_gen}/chain128_selftest.cpp)
list(APPEND codegen_compile_jobs "chain128|chain128|${wide_gen}")

ltlc_add_test(codegen_tests SOURCES ${codegen_sources}
  DEPS ltlc::pipeline LABELS unit)
target_compile_definitions(codegen_tests PRIVATE
    LTLC_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden/codegen"
    LTLC_WIDE_HEADER="${wide_gen}/chain128_controller.h"
    LTLC_WIDE_SPEC="${wide_spec}")

# The compile matrix: small TUs (one per spec and configuration).
set(LTLC_CODEGEN_STRICT_FLAGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
    -fno-exceptions -fno-rtti -O1)
find_program(LTLC_GXX NAMES g++)
find_program(LTLC_CLANGXX NAMES clang++)
foreach(job IN LISTS codegen_compile_jobs)
  string(REPLACE "|" ";" parts "${job}")
  list(GET parts 0 stem)
  list(GET parts 1 ID)
  list(GET parts 2 gen)
  foreach(cxx IN ITEMS LTLC_GXX LTLC_CLANGXX)
    if(NOT ${cxx})
      continue()
    endif()
    get_filename_component(cxxname ${${cxx}} NAME)
    string(MAKE_C_IDENTIFIER ${cxxname} cxxid)
    foreach(std IN ITEMS 17 20)
      set(name codegen_compile_${ID}_${cxxid}_${std})
      add_test(NAME ${name}
        COMMAND ${CMAKE_COMMAND}
          -DCXX=${${cxx}} -DSTD=${std} -DGEN=${gen} -DSTEM=${stem} -DNS=cg_${ID}
          "-DFLAGS=${LTLC_CODEGEN_STRICT_FLAGS}"
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/instantiate.cpp
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/matrix/${name}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_run.cmake)
      set_tests_properties(${name} PROPERTIES LABELS "codegen-compile")
    endforeach()
  endforeach()
endforeach()

# The CMake package and ltlc_generate, from a staged install.
add_test(NAME codegen_install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSTAGE=${CMAKE_CURRENT_BINARY_DIR}/install_stage
    -DCONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/examples/consumer
    -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer_build
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(codegen_install_consumer PROPERTIES LABELS "install" TIMEOUT 300)

# A task with timer observations: observe(x) without the timers is a compile error.
add_test(NAME codegen_observe_needs_timers
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DGEN=${CMAKE_CURRENT_BINARY_DIR}/gen/timer3
    -DHEADER=timer3_controller.h -DNS=cg_timer3
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/observe_without_timers.cpp
    "-DEXPECT=observers read virtual timers"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail.cmake)
set_tests_properties(codegen_observe_needs_timers PROPERTIES LABELS "codegen-compile")
