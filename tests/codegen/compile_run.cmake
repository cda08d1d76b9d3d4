# cmake -DCXX= -DSTD= -DGEN= -DSTEM= -DNS= -DFLAGS= -DSOURCE= -DOUT= -P compile_run.cmake
# Builds tests/codegen/instantiate.cpp around a generated self test with the
# strict flags, then runs it (exit status of the program = test result).
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
execute_process(
  COMMAND ${CXX} -std=c++${STD} ${FLAGS} -I${GEN} "-DLTLC_CG_SELFTEST=\"${STEM}_selftest.cpp\""
          -DLTLC_CG_NS=${NS} ${SOURCE} -o ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compiling ${STEM} with ${CXX} -std=c++${STD} failed:\n${out}${err}")
endif()
execute_process(COMMAND ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OUT} exited with ${rc}")
endif()
