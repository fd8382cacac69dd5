# The gate-release case (rigid bed; cases/usgs_gate_release.yaml at its dp, 0.05 m, with its
# leapfrog, lagged rheology and Courant number 0.3, whose arrivals are within 0.5 / 0.3 % of
# dp 0.1's and 0.0 / 3.2 % of dp 0.025's) against the USGS gauges, to 8 s (past the 66 m
# arrival): arrival times at 32 and 66 m within 10 % and the peak flow thickness at 32 m
# within 25 % (issue 11's acceptance; measured in the run to 11.5 s: +7 / -6 %, 32 m peak
# -18 %; with the Courant number 0.2 of before 2026-12-25, +7 / -5 % and -18 %). The 66 m
# peak is not checked: a pulse's height, it moved by up to 20 points between runs that
# differ by a perturbation of 1e-6 dp (docs/validation.md, the model without segregation);
# the arrivals and the 32 m peak by under 0.5 and 2 points.
include(${CMAKE_CURRENT_LIST_DIR}/../run_checked.cmake)
set(run ${OUT}/gate_release)
file(REMOVE_RECURSE ${run})
run_checked(WHAT "the run" COMMAND ${BIN} run ${SOURCE}/cases/usgs_gate_release.yaml --out ${run} --quiet
                                   --set time.end=8 --set output.vtk=false)
run_checked(WHAT "the comparison with the data" SHOW
            COMMAND ${PYTHON} ${SOURCE}/scripts/compare_flume.py ${run} --check 0.10 0.25 --peaks-at 32)
