# pytest suites of the Python module (docs/python.md), label `python`: one ctest case per
# test_*.py, and the tutorial of docs/python.md run as a doctest.  They import the package
# from the build tree and compare with the artifacts of the ltlc executable.
# The generated C++ controller of two specs, driven by a small program, is the reference
# for ltlc.Controller (test_controller.py).
set(oracle_sources)
foreach(stem IN ITEMS loizou2004 timer3)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen/${stem})
  add_custom_command(
    OUTPUT ${gen}/${stem}_controller.h
    COMMAND ltlc codegen ${PROJECT_SOURCE_DIR}/specs/${stem}.ltlc -o ${gen} --namespace ${stem}
    DEPENDS ltlc ${PROJECT_SOURCE_DIR}/specs/${stem}.ltlc
    COMMENT "ltlc codegen ${stem} (Python controller reference)"
    VERBATIM)
  list(APPEND oracle_sources ${gen}/${stem}_controller.h)
endforeach()
add_executable(python_controller_oracle controller_oracle.cpp ${oracle_sources})
target_include_directories(python_controller_oracle PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/gen/loizou2004
                           ${CMAKE_CURRENT_BINARY_DIR}/gen/timer3)
ltlc_set_warnings(python_controller_oracle)

set(LTLC_PYTHON_TEST_ENV
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "LTLC_BINARY=$<TARGET_FILE:ltlc>"
    "LTLC_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "LTLC_CONTROLLER_ORACLE=$<TARGET_FILE:python_controller_oracle>"
    "PYTHONDONTWRITEBYTECODE=1")
file(GLOB LTLC_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test IN LISTS LTLC_PYTHON_TESTS)
  get_filename_component(stem ${test} NAME_WE)
  add_test(NAME python/${stem}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python/${stem} PROPERTIES LABELS python TIMEOUT 300
                       ENVIRONMENT "${LTLC_PYTHON_TEST_ENV}")
endforeach()
add_test(NAME python/docs_tutorial
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --doctest-glob=python.md
                 ${PROJECT_SOURCE_DIR}/docs/python.md
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python/docs_tutorial PROPERTIES LABELS python TIMEOUT 300
                     ENVIRONMENT "${LTLC_PYTHON_TEST_ENV}")

# The installed package (label install, like the codegen consumer test).
add_test(NAME python/install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSTAGE=${CMAKE_CURRENT_BINARY_DIR}/install_stage
                 -DINSTALL_DIR=${LTLC_PYTHON_INSTALL_DIR} -DPYTHON=${Python_EXECUTABLE}
                 -DSPEC=${PROJECT_SOURCE_DIR}/specs/loizou2004.ltlc
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(python/install PROPERTIES LABELS "python;install" TIMEOUT 300)
