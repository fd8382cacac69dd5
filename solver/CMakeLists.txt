# The core: plain C++/OpenMP with Eigen and yaml-cpp. No VTK or ParaView here.
add_library(debrisflow_core STATIC
  config/case_reader.cpp
  config/material_reader.cpp
  core/cell_grid.cpp
  core/particles.cpp
  diagnostics/bed_grid.cpp
  diagnostics/flow_diagnostics.cpp
  run/driver.cpp
  setup/geometry.cpp
  setup/initial_state.cpp
  setup/run_estimate.cpp
  shapes/box.cpp
  shapes/channel.cpp
  shapes/flume.cpp
  shapes/polygon.cpp
  shapes/registry.cpp
  shapes/wall.cpp
  simulation.cpp
  simulation_particles.cpp
  state/checkpoint_state.cpp
  state/guard.cpp
  state/output_view.cpp
  yaml/document.cpp
  yaml/yaml_map.cpp
)
add_library(debrisflow::core ALIAS debrisflow_core)
target_include_directories(debrisflow_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(debrisflow_core
  PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX
  PRIVATE debrisflow_warnings)
target_compile_definitions(debrisflow_core PUBLIC DEBRISFLOW_VERSION="${PROJECT_VERSION}")
