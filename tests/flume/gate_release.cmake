# The gate-release case (rigid bed) against the USGS gauges at 32 and 66 m: arrival
# times within 10 % and peak flow thickness within 30 % (issue 5's acceptance).
include(${CMAKE_CURRENT_LIST_DIR}/../run_checked.cmake)
set(run ${OUT}/gate_release)
file(REMOVE_RECURSE ${run})
run_checked(WHAT "the run" COMMAND ${BIN} run ${SOURCE}/cases/usgs_gate_release.yaml --out ${run} --quiet
                                   --set time.end=11)
run_checked(WHAT "the comparison with the data" SHOW
            COMMAND ${PYTHON} ${SOURCE}/scripts/compare_flume.py ${run} --check 0.10 0.30)
