# Configures and builds debrisflow with DEBRISFLOW_WITH_CATALYST=OFF, then runs its unit
# and command-line tests, and checks that asking for a pipeline says Catalyst is missing.
include(${CMAKE_CURRENT_LIST_DIR}/run_checked.cmake)
run_checked(WHAT "configuring" COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BUILD} -DCMAKE_BUILD_TYPE=Release
                                        -DDEBRISFLOW_WITH_CATALYST=OFF)
if(NOT out MATCHES "The following features have been disabled:[^\n]*\n+ \\* Catalyst")
  message(FATAL_ERROR "the configure summary does not list Catalyst as disabled:\n${out}")
endif()
# only what the unit and command-line tests run (the physics tests are the same code with
# or without the adaptor, and built by the main build)
run_checked(WHAT "building" COMMAND ${CMAKE_COMMAND} --build ${BUILD} -j 2 --target debrisflow debrisflow_unit_tests)
run_checked(WHAT "the unit and command-line tests without Catalyst" SHOW
            COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${BUILD} -L "unit|cli" --output-on-failure -j 2)
execute_process(COMMAND ${BUILD}/app/debrisflow run ${SOURCE}/cases/dam_break_2d.yaml --out ${BUILD}/refused
                        --catalyst extracts RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "built without the Catalyst adaptor")
  message(FATAL_ERROR "a pipeline request was not refused clearly (${rc}): ${err}")
endif()
