add_executable(debrisflow main.cpp cli.cpp insitu_setup.cpp machine_memory.cpp progress.cpp restart.cpp run_command.cpp run_directory.cpp
  run_log.cpp run_stats.cpp signals.cpp virtual_display.cpp)
target_link_libraries(debrisflow PRIVATE debrisflow_core debrisflow_vtk debrisflow_csv debrisflow_checkpoint
  debrisflow_warnings)
target_compile_definitions(debrisflow PRIVATE DEBRISFLOW_PIPELINES_DIR="${PROJECT_SOURCE_DIR}/pipelines")
if(DEBRISFLOW_WITH_CATALYST)
  target_link_libraries(debrisflow PRIVATE debrisflow_insitu_scripts ${CMAKE_DL_LIBS})
  add_dependencies(debrisflow debrisflow_catalyst)  # the module it loads
  target_compile_definitions(debrisflow PRIVATE DEBRISFLOW_WITH_CATALYST=1)
endif()
install(TARGETS debrisflow)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/pipelines/ DESTINATION share/debrisflow/pipelines FILES_MATCHING PATTERN "*.py")
