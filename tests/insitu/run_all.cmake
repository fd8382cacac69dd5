# Runs the in-situ case; no line of the output may contain ERROR; then check_outputs.py
# checks the images and extracts.
include(${CMAKE_CURRENT_LIST_DIR}/../run_checked.cmake)
file(REMOVE_RECURSE ${OUT})
run_checked(WHAT "the run" SHOW COMMAND ${BIN} run ${CASE} --out ${OUT} --quiet)
if("${out}${err}" MATCHES "ERROR")
  message(FATAL_ERROR "the output contains ERROR:\n${out}\n${err}")
endif()
if(NOT "${err}" STREQUAL "")
  message(FATAL_ERROR "unexpected messages on standard error:\n${err}")
endif()
run_checked(WHAT "checking the outputs" SHOW COMMAND ${PYTHON} ${CHECK} ${OUT})
