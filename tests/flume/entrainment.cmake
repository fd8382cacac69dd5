# The 6 m^3 release over a rigid, a dry and a wet bed to t = 10 s at dp = 0.1 m (the
# cases' own dp, 0.03, takes about 30 minutes a bed), then check_entrainment.py compares
# the three.
include(${CMAKE_CURRENT_LIST_DIR}/../run_checked.cmake)
foreach(bed rigid dry wet)
  file(REMOVE_RECURSE ${OUT}/${bed})
  run_checked(WHAT "the ${bed}-bed run" COMMAND ${BIN} run ${SOURCE}/cases/usgs_entrainment_${bed}.yaml
                                                --out ${OUT}/${bed} --quiet --set dp=0.1 --set time.end=10.05)
endforeach()
run_checked(WHAT "the comparison of the three beds" SHOW COMMAND ${PYTHON} ${CHECK} ${OUT}/rigid ${OUT}/dry ${OUT}/wet)
