# cmake -DCXX= -DGEN= -DHEADER= -DNS= -DSOURCE= -DEXPECT= -P compile_fail.cmake
# Compiles SOURCE against a generated header and passes only if the compiler rejects it
# with a message containing EXPECT.
execute_process(
  COMMAND ${CXX} -std=c++17 -fsyntax-only -I${GEN} "-DLTLC_CG_HEADER=\"${HEADER}\""
          -DLTLC_CG_NS=${NS} ${SOURCE}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled against ${HEADER}; it must not")
endif()
string(FIND "${out}${err}" "${EXPECT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "rejected, but without \"${EXPECT}\":\n${out}${err}")
endif()
