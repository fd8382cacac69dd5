# In-situ tests: the binary with Catalyst pipelines (label "insitu"). They start their
# own Xvfb when there is no DISPLAY.
set(bin $<TARGET_FILE:debrisflow>)
# The shipped pipelines, without a DISPLAY: they draw their own pictures, so no X
# server may be started (NO_XVFB).
add_test(NAME insitu.all_pipelines
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_COMMAND} -DBIN=${bin} -DNO_XVFB=ON -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/../cases/insitu_2d.yaml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/all -DPYTHON=${DEBRISFLOW_PYTHON}
          -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py -P ${CMAKE_CURRENT_SOURCE_DIR}/run_all.cmake)
# The 3-D views (centre plane, top view, plan view of the bed), and a pipeline with a
# ParaView view of its own ("# renders: yes": Xvfb when there is no display).
add_test(NAME insitu.views_3d
  COMMAND ${CMAKE_COMMAND} -DBIN=${bin} -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/../cases/insitu_3d.yaml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/views_3d -DPYTHON=${DEBRISFLOW_PYTHON}
          "-DARGS=--catalyst;${CMAKE_CURRENT_SOURCE_DIR}/../cases/paraview_view.py"
          -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_views_3d.py -P ${CMAKE_CURRENT_SOURCE_DIR}/run_all.cmake)
# A pipeline with a ParaView view, no DISPLAY and no Xvfb on the PATH: one line saying
# what to install, exit 2, before anything is written.
add_test(NAME insitu.views_without_xvfb
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY PATH=/nonexistent ${CMAKE_COMMAND} -DBIN=${bin}
          -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml "-DEXPECT=need an X server.*Xvfb is not installed"
          "-DARGS=--catalyst;${CMAKE_CURRENT_SOURCE_DIR}/../cases/paraview_view.py"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/no_xvfb -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_error.cmake)
add_test(NAME insitu.missing_script
  COMMAND ${CMAKE_COMMAND} -DBIN=${bin} -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          "-DEXPECT=pipeline /nonexistent/pipeline.py: no such script" "-DARGS=--catalyst;/nonexistent/pipeline.py"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/missing -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_error.cmake)
add_test(NAME insitu.broken_at_load
  COMMAND ${CMAKE_COMMAND} -DBIN=${bin} -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/../cases/broken_at_load.py -DOUT=${CMAKE_CURRENT_BINARY_DIR}/broken
          -P ${CMAKE_CURRENT_SOURCE_DIR}/broken_at_load.cmake)
# A shipped pipeline on a run that lacks its array (the pore-pressure map on a Newtonian
# dam break): refused at load, naming the array and what brings it.
add_test(NAME insitu.pipeline_needs_its_array
  COMMAND ${CMAKE_COMMAND} -DBIN=${bin} -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          -DSCRIPT=${PROJECT_SOURCE_DIR}/pipelines/pore_pressure_ratio.py -DOUT=${CMAKE_CURRENT_BINARY_DIR}/needs_array
          "-DEXPECT=KeyError: \"the particles channel has no array 'lambda' \\(it comes only with a viscoplastic material\\)\""
          -P ${CMAKE_CURRENT_SOURCE_DIR}/broken_at_load.cmake)
add_test(NAME insitu.broken_later
  COMMAND ${CMAKE_COMMAND} -DBIN=${bin} -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/../cases/broken_later.py -DOUT=${CMAKE_CURRENT_BINARY_DIR}/later
          -P ${CMAKE_CURRENT_SOURCE_DIR}/broken_later.cmake)
# Looks at the pictures of that run: the window shows the debris where the solver says
# the front is and background ahead of it, the legend has its title, the overview its
# frame (check_images.py).
add_test(NAME insitu.images_show_the_front
  COMMAND ${DEBRISFLOW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_images.py ${CMAKE_CURRENT_BINARY_DIR}/all)
# The end-of-run step without ffmpeg and with an unreadable diagnostics.csv: a note, a
# warning, nothing raised, nothing lost (check_finish.py; plain Python, seconds).
add_test(NAME insitu.finish_fails_softly
  COMMAND ${DEBRISFLOW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_finish.py ${PROJECT_SOURCE_DIR}/pipelines)
set_tests_properties(insitu.finish_fails_softly PROPERTIES LABELS insitu TIMEOUT 60)
set_tests_properties(insitu.all_pipelines PROPERTIES FIXTURES_SETUP insitu_run)
set_tests_properties(insitu.images_show_the_front PROPERTIES FIXTURES_REQUIRED insitu_run LABELS insitu TIMEOUT 120)
set_tests_properties(insitu.views_without_xvfb PROPERTIES LABELS insitu TIMEOUT 60)
set_tests_properties(insitu.all_pipelines insitu.views_3d insitu.missing_script insitu.broken_at_load
  insitu.pipeline_needs_its_array insitu.broken_later
  PROPERTIES LABELS insitu TIMEOUT 600 PROCESSORS 2)
# SIGTERM with pipelines running: a checkpoint and exit 143, as without them
add_test(NAME insitu.stop_keeps_checkpoint
  COMMAND ${DEBRISFLOW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stop_keeps_checkpoint.py ${bin}
          ${CMAKE_CURRENT_SOURCE_DIR}/../cases/insitu_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/stop)

set_tests_properties(insitu.stop_keeps_checkpoint PROPERTIES LABELS insitu TIMEOUT 300)
