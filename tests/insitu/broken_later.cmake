# A pipeline that raises during the run is reported with the step number, and the run
# finishes with its other outputs.
include(${CMAKE_CURRENT_LIST_DIR}/../run_checked.cmake)
file(REMOVE_RECURSE ${OUT})
run_checked(WHAT "the run" COMMAND ${BIN} run ${CASE} --out ${OUT} --quiet --catalyst ${SCRIPT}
                                   --set time.end=0.05 --set dp=0.0073)
if(NOT err MATCHES "warning: pipeline broken_later failed at step [0-9]+ \\(t = [0-9.e-]+ s\\): ValueError: failing at call 2 on purpose")
  message(FATAL_ERROR "the failure is not reported with its step:\n${err}")
endif()
file(GLOB vtps ${OUT}/particles/*.vtp)
list(LENGTH vtps n)
if(n LESS 6)
  message(FATAL_ERROR "the run stopped writing its particles (${n} files)")
endif()
message(STATUS "ok: ${n} particle files; ${err}")
