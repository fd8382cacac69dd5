# A restart checks memory as a fresh run does: a short run, then --restart with a
# --max-memory below what the case needs must exit with 2 naming --max-memory.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${BIN} run ${CASE} --out ${OUT} --quiet --set time.end=0.002
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the first run failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${BIN} run --restart ${OUT} --max-memory 4M
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${err}" err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "^error: --restart .*asks for [0-9]+ particles.*more than --max-memory 4 MiB")
  message(FATAL_ERROR "expected exit 2 and the memory refusal, got ${rc}:\n${out}\n${err}")
endif()
message(STATUS "ok: ${err}")
