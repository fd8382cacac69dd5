find_package(GTest REQUIRED)
include(GoogleTest)

set(DF_TEST_DEFS
  DEBRISFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEBRISFLOW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DEBRISFLOW_TEST_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases")

# Fast tests of single pieces (label "unit": also run under the sanitizers).
add_executable(debrisflow_unit_tests
  unit/case_reader_test.cpp
  unit/cell_grid_test.cpp
  unit/cli_parse_test.cpp
  unit/diagnostics_csv_test.cpp
  unit/geometry_test.cpp
  unit/kernel_test.cpp
  unit/laws_test.cpp
  unit/neighbour_list_test.cpp
  unit/operators_test.cpp
  unit/erosion_rate_test.cpp
  unit/pore_pressure_test.cpp
  unit/rheology_test.cpp
  unit/run_estimate_test.cpp
  unit/tait_test.cpp
  unit/thread_ranges_test.cpp
  unit/wall_surface_test.cpp)
target_include_directories(debrisflow_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(debrisflow_unit_tests PRIVATE debrisflow_core debrisflow_app GTest::gtest_main debrisflow_warnings)
target_compile_definitions(debrisflow_unit_tests PRIVATE ${DF_TEST_DEFS})
if(DEBRISFLOW_WITH_CATALYST)
  target_sources(debrisflow_unit_tests PRIVATE unit/pipeline_script_test.cpp)
  target_compile_definitions(debrisflow_unit_tests PRIVATE DEBRISFLOW_TEST_PIPELINES_DIR="${PROJECT_SOURCE_DIR}/pipelines")
endif()
gtest_discover_tests(debrisflow_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Whole simulations against references (label "physics"); each uses both cores.
add_executable(debrisflow_physics_tests
  physics/basal_friction_test.cpp
  physics/dam_break_test.cpp
  physics/entrainment_test.cpp
  physics/force_pass_test.cpp
  physics/erosion_by_stress_test.cpp
  physics/hydrostatic_test.cpp
  physics/lagged_rheology_test.cpp
  physics/poiseuille_test.cpp
  physics/pore_pressure_test.cpp
  physics/gauge_test.cpp
  physics/restart_test.cpp
  physics/slump_test.cpp
  physics/static_bed_test.cpp
  physics/thread_determinism_test.cpp
  physics/wall_surface_test.cpp)
target_include_directories(debrisflow_physics_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(debrisflow_physics_tests PRIVATE debrisflow_core debrisflow_checkpoint GTest::gtest_main
  debrisflow_warnings)
target_compile_definitions(debrisflow_physics_tests PRIVATE ${DF_TEST_DEFS})
gtest_discover_tests(debrisflow_physics_tests PROPERTIES LABELS physics PROCESSORS 2 TIMEOUT 900 DISCOVERY_TIMEOUT 60)

# The command line on good and bad input.
add_subdirectory(cli)

# The build and the unit and command-line tests without the Catalyst adaptor (only the
# binary differs; the core and its physics tests are the same code).
if(DEBRISFLOW_WITH_CATALYST)
  add_test(NAME build.without_catalyst
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${CMAKE_BINARY_DIR}/without-catalyst
            -P ${CMAKE_CURRENT_SOURCE_DIR}/build_without_catalyst.cmake)
  set_tests_properties(build.without_catalyst PROPERTIES LABELS build TIMEOUT 1200 PROCESSORS 2)
endif()

# Catalyst pipelines; the checks need Debian's Python (Pillow comes with ParaView).
find_program(DEBRISFLOW_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)

# The layout of solver/: no file over 350 lines, no include cycle between its folders.
if(DEBRISFLOW_PYTHON)
  add_test(NAME layout.solver COMMAND ${DEBRISFLOW_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_solver_layout.py
                                      ${PROJECT_SOURCE_DIR}/solver)
  set_tests_properties(layout.solver PROPERTIES LABELS unit)
endif()
if(DEBRISFLOW_WITH_CATALYST)
  add_subdirectory(insitu)
endif()

# The USGS flume against the measured data; the comparison needs numpy.
add_subdirectory(flume)

# Checkpoints, signals and the guard, through the binary.
add_subdirectory(checkpoint)
