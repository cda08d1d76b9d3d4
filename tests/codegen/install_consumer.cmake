# Stages `cmake --install` of the ltlc build, then configures, builds and runs
# examples/consumer against the staged package (find_package(ltlc CONFIG) +
# ltlc_generate).
file(REMOVE_RECURSE ${STAGE} ${CONSUMER_BUILD})
macro(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}${err}")
  endif()
endmacro()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${STAGE})
if(NOT EXISTS ${STAGE}/lib/cmake/ltlc/ltlcConfig.cmake AND
   NOT EXISTS ${STAGE}/lib64/cmake/ltlc/ltlcConfig.cmake)
  message(FATAL_ERROR "no ltlcConfig.cmake under ${STAGE}")
endif()
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${STAGE})
run(${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
run(${CONSUMER_BUILD}/consumer)
message("${out}")
# Rebuilt when the spec changes: touching the spec must regenerate the header.
file(GLOB header ${CONSUMER_BUILD}/ltlc_generated/*/*_controller.h
     ${CONSUMER_BUILD}/*/*_controller.h)
