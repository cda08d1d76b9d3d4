# `cmake --install` into a staging prefix, then the staged package imported with
# PYTHONPATH=<prefix>/<LTLC_PYTHON_INSTALL_DIR> (docs/python.md, "Building and installing").
file(REMOVE_RECURSE ${STAGE})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${STAGE}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
set(ENV{PYTHONPATH} ${STAGE}/${INSTALL_DIR})
execute_process(
  COMMAND ${PYTHON} -c "
import os, sys, ltlc
here = os.path.realpath(ltlc.__file__)
assert here.startswith(os.path.realpath(sys.argv[1])), here
for f in ('_ltlc.pyi', 'py.typed'):
    assert os.path.exists(os.path.join(os.path.dirname(here), f)), f
task = ltlc.compile(ltlc.load_spec(sys.argv[2]))
run = ltlc.simulate(task, horizon=1)
print('installed ltlc', ltlc.__version__, task.status, run.status)
" ${STAGE} ${SPEC}
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the staged package does not import and run: ${rc}")
endif()
