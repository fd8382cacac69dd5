# The command's code as a library (the unit tests link it), and the command itself.
add_library(debrisflow_app STATIC app_settings.cpp cli.cpp insitu_setup.cpp machine_memory.cpp progress.cpp restart.cpp run_command.cpp
  run_directory.cpp run_log.cpp run_stats.cpp signals.cpp virtual_display.cpp)
target_include_directories(debrisflow_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(debrisflow_app PUBLIC debrisflow_core debrisflow_vtk debrisflow_csv debrisflow_checkpoint
  PRIVATE debrisflow_warnings)
target_compile_definitions(debrisflow_app PRIVATE DEBRISFLOW_PIPELINES_DIR="${PROJECT_SOURCE_DIR}/pipelines")
if(DEBRISFLOW_WITH_CATALYST)
  target_link_libraries(debrisflow_app PUBLIC debrisflow_insitu_scripts ${CMAKE_DL_LIBS})
  target_compile_definitions(debrisflow_app PRIVATE DEBRISFLOW_WITH_CATALYST=1)
endif()

add_executable(debrisflow main.cpp)
target_link_libraries(debrisflow PRIVATE debrisflow_app debrisflow_warnings)
if(DEBRISFLOW_WITH_CATALYST)
  add_dependencies(debrisflow debrisflow_catalyst)  # the module it loads
endif()
install(TARGETS debrisflow)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/pipelines/ DESTINATION share/debrisflow/pipelines FILES_MATCHING PATTERN "*.py")
