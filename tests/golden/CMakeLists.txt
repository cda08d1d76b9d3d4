# Golden tests: every file under tests/golden whose first line holds a
# `RUN: <command>` comment is one ctest case (label `golden`), run by
# run_golden.sh and compared with its `.expected` sibling.  Rewrite the
# expectations with `LTLC_UPDATE_GOLDEN=1 ctest -L golden` and review the diff.
file(GLOB_RECURSE LTLC_GOLDEN_FILES CONFIGURE_DEPENDS
     LIST_DIRECTORIES false RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT LTLC_GOLDEN_FILES)
foreach(case IN LISTS LTLC_GOLDEN_FILES)
  if(case MATCHES "(\\.expected|\\.sh|\\.md|CMakeLists\\.txt)$")
    continue()
  endif()
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${case} first_line LIMIT_COUNT 1)
  if(NOT first_line MATCHES "RUN:")
    continue()
  endif()
  add_test(NAME golden/${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.sh $<TARGET_FILE:ltlc> ${case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(golden/${case} PROPERTIES LABELS golden)
endforeach()
