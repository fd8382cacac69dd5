# The USGS flume in 2-D (the gate release at dp 0.05 m, the entrainment cases at 0.1 m),
# against the measured gauge data (label "flume").
set(bin $<TARGET_FILE:debrisflow>)
add_test(NAME flume.gate_release_against_data
  COMMAND ${CMAKE_COMMAND} -DBIN=${bin} -DPYTHON=${DEBRISFLOW_PYTHON} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/gate_release.cmake)
add_test(NAME flume.entrainment_rigid_dry_wet
  COMMAND ${CMAKE_COMMAND} -DBIN=${bin} -DPYTHON=${DEBRISFLOW_PYTHON} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_entrainment.py
          -P ${CMAKE_CURRENT_SOURCE_DIR}/entrainment.cmake)
set_tests_properties(flume.gate_release_against_data flume.entrainment_rigid_dry_wet
  PROPERTIES LABELS flume TIMEOUT 1200 PROCESSORS 2)
