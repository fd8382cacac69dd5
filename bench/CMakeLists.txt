# Benchmarks: figures, never pass/fail. `cmake --build --preset release --target bench`
add_executable(debrisflow-bench bench_main.cpp)
target_link_libraries(debrisflow-bench PRIVATE debrisflow_core debrisflow_app debrisflow_warnings)
add_custom_target(bench
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
  DEPENDS debrisflow-bench
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  USES_TERMINAL)
