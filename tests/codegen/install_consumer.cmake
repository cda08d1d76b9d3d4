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
# Build a copy of the consumer so that the spec can be edited below.
set(src ${CONSUMER_BUILD}_src)
file(REMOVE_RECURSE ${src})
file(COPY ${CONSUMER_SOURCE}/ DESTINATION ${src})
run(${CMAKE_COMMAND} -S ${src} -B ${CONSUMER_BUILD} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${STAGE})
run(${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
run(${CONSUMER_BUILD}/consumer)
message("${out}")
# Rebuilt when the spec changes: an edited spec must give a header with its new hash.
set(header ${CONSUMER_BUILD}/ltlc_generated/paper_controller/loizou2004_controller.h)
file(READ ${header} before)
file(APPEND ${src}/loizou2004.ltlc "# edited by the install test\n")
file(SHA256 ${src}/loizou2004.ltlc new_hash)
run(${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
file(READ ${header} after)
string(FIND "${after}" "${new_hash}" found)
if(found EQUAL -1 OR before STREQUAL after)
  message(FATAL_ERROR "the header was not regenerated after the spec changed")
endif()
