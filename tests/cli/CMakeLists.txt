# Every file in tests/cases/bad/ is a broken case whose first line reads
#   # expect: <regular expression>
# The binary must exit with status 2, print one error line matching it, and write no
# results.
file(GLOB bad_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../cases/bad/*.yaml)
foreach(case ${bad_cases})
  get_filename_component(stem ${case} NAME_WE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case})
  file(STRINGS ${case} first LIMIT_COUNT 1)
  string(REGEX REPLACE "^# expect: " "" expect "${first}")
  add_test(NAME cli.bad_input.${stem}
    COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=${case} -DEXPECT=${expect}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad/${stem} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
  set_tests_properties(cli.bad_input.${stem} PROPERTIES LABELS "cli;unit")
endforeach()

# Command-line errors that are not about a case file.
add_test(NAME cli.missing_case_file
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=/nonexistent/case.yaml
          "-DEXPECT=/nonexistent/case.yaml: no such case file" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/missing
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
add_test(NAME cli.bad_override
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          "-DEXPECT=materials.water.density \\(set on the command line\\): must be > 0" "-DARGS=--set;materials.water.density=-5"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/override -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
add_test(NAME cli.help COMMAND debrisflow --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "usage:.*debrisflow run CASE.yaml" LABELS "cli;unit")
add_test(NAME cli.version COMMAND debrisflow --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^debrisflow [0-9]+\\.[0-9]+\\.[0-9]+" LABELS "cli;unit")
set_tests_properties(cli.missing_case_file cli.bad_override PROPERTIES LABELS "cli;unit")

# A short run whose output ParaView reads back (pvpython), and which refuses to
# overwrite itself without --force.
find_program(PVPYTHON pvpython)
if(PVPYTHON)
  add_test(NAME cli.vtk_output_reads_in_paraview
    COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DPVPYTHON=${PVPYTHON}
            -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/vtk_run
            -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/read_vtp.py -P ${CMAKE_CURRENT_SOURCE_DIR}/vtk_roundtrip.cmake)
  set_tests_properties(cli.vtk_output_reads_in_paraview PROPERTIES LABELS cli TIMEOUT 300)
endif()

# A case that asks for more than the machine has stops at once (issue: a typo in dp):
# within 2 s, under 100 MiB resident, with the estimate in the message.
add_test(NAME cli.refuses_mistaken_dp
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          "-DARGS=--set;dp=1e-9" "-DEXPECT=dp = 1e-09 m asks for 4.26e\\+16 particles .*more than the 2\\^32"
          -DMAX_MIB=100 -DMAX_SECONDS=2 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mistaken_dp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/refuse_quickly.cmake)
add_test(NAME cli.refuses_more_than_available
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          "-DARGS=--set;dp=4e-6" "-DEXPECT=dp = 4e-06 m asks for 2.67e\\+09 particles .*TiB more memory at peak, more than the .* available \\(MemAvailable\\)"
          -DMAX_MIB=100 -DMAX_SECONDS=2 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/too_fine
          -P ${CMAKE_CURRENT_SOURCE_DIR}/refuse_quickly.cmake)
add_test(NAME cli.refuses_over_max_memory
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          "-DARGS=--set;dp=1e-4;--max-memory;1G" "-DEXPECT=asks for 4307018 particles .* more than --max-memory 1 GiB"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/max_memory -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
# a 3-D case over the limit with its lists, under it without them: the refusal says so
add_test(NAME cli.refusal_offers_the_cell_walk
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=${PROJECT_SOURCE_DIR}/bench/cases/dam_break_3d_bench.yaml
          "-DARGS=--set;dp=0.005;--max-memory;1G" "-DEXPECT=more than --max-memory 1 GiB; use a larger dp, numerics.neighbour_search: cells \\(about [0-9]+ MiB\\) or raise"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cells_hint -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
# over the limit with the masks too, under it with the plain walk
add_test(NAME cli.refusal_offers_the_plain_walk
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=${PROJECT_SOURCE_DIR}/bench/cases/dam_break_3d_bench.yaml
          "-DARGS=--set;dp=0.005;--max-memory;520M" "-DEXPECT=more than --max-memory 520 MiB; use a larger dp, numerics.neighbour_search: walk \\(about [0-9]+ MiB\\) or raise"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/walk_hint -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
add_test(NAME cli.restart_checks_memory
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DCASE=${PROJECT_SOURCE_DIR}/cases/dam_break_2d.yaml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/restart_memory -P ${CMAKE_CURRENT_SOURCE_DIR}/restart_memory.cmake)
set_tests_properties(cli.refuses_mistaken_dp cli.refuses_more_than_available cli.refuses_over_max_memory
  cli.refusal_offers_the_cell_walk cli.refusal_offers_the_plain_walk
  cli.restart_checks_memory PROPERTIES LABELS "cli;unit")
# The estimate against the measured peak (2-D dam break, 2-D flume over an erodible bed, 3-D dam break; a
# few steps each, about 100k particles so that the data outweigh the program itself).
add_test(NAME cli.memory_estimate
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:debrisflow> -DSRC=${PROJECT_SOURCE_DIR} -DTOL_PERCENT=30
          "-DRUNS=cases/dam_break_2d.yaml|dp=0.0008|time.end=0.0003;cases/usgs_entrainment_dry.yaml|dp=0.0125|time.end=0.001;bench/cases/dam_break_3d_bench.yaml|dp=0.0165|time.end=0.0005;bench/cases/dam_break_3d_bench.yaml|dp=0.0165|time.end=0.0005|numerics.neighbour_search=cells;bench/cases/dam_break_3d_bench.yaml|dp=0.0165|time.end=0.0005|numerics.neighbour_search=walk"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/memory_estimate -P ${CMAKE_CURRENT_SOURCE_DIR}/memory_estimate.cmake)
set_tests_properties(cli.memory_estimate PROPERTIES LABELS cli PROCESSORS 2 TIMEOUT 600)
# A viscous-limited run with the Verlet scheme ends with a warning (its leapfrog amplifies
# the viscous modes, docs/model.md "Time integration"); the case's own symplectic scheme
# does not. Bingham channel: dt = cfl h^2 / nu_max, so the viscous number is cfl = 0.2.
add_test(NAME cli.verlet_viscous_warning
  COMMAND debrisflow run ${PROJECT_SOURCE_DIR}/cases/bingham_poiseuille_2d.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/verlet_warn
          --force --quiet --threads 1 --set numerics.integrator=verlet --set time.end=0.01 --set output.vtk=false)
set_tests_properties(cli.verlet_viscous_warning PROPERTIES LABELS "cli;unit"
  PASS_REGULAR_EXPRESSION "viscous number nu dt/h\\^2 up to 0\\.2\\).*warning: Verlet at a viscous number of 0\\.2 ")
add_test(NAME cli.symplectic_no_viscous_warning
  COMMAND debrisflow run ${PROJECT_SOURCE_DIR}/cases/bingham_poiseuille_2d.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/symplectic_warn
          --force --quiet --threads 1 --set time.end=0.01 --set output.vtk=false)
set_tests_properties(cli.symplectic_no_viscous_warning PROPERTIES LABELS "cli;unit"
  PASS_REGULAR_EXPRESSION "viscous number nu dt/h\\^2 up to" FAIL_REGULAR_EXPRESSION "warning: Verlet")
