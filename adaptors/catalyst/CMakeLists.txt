# The ParaView Catalyst adaptor (optional: DEBRISFLOW_WITH_CATALYST), in two parts:
#  - debrisflow_insitu_scripts: what the command needs to plan a run's pipelines (no VTK);
#  - libdebrisflow_catalyst.so: the sink itself, a module the command loads with dlopen
#    only when a run has pipelines (insitu_sink.hpp says why). It sits next to the
#    debrisflow executable in the build tree, and in lib/debrisflow when installed.
add_library(debrisflow_insitu_scripts STATIC pipeline_script.cpp)
target_include_directories(debrisflow_insitu_scripts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(debrisflow_insitu_scripts PUBLIC debrisflow_core PRIVATE debrisflow_warnings)

find_package(Python3 3.11 REQUIRED COMPONENTS Development)  # ParaView's own interpreter

add_library(debrisflow_catalyst MODULE catalyst_sink.cpp output_capture.cpp module_entry.cpp pipeline_script.cpp
  ../vtk/polydata.cpp)
target_include_directories(debrisflow_catalyst PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(debrisflow_catalyst
  PRIVATE debrisflow_core ParaView::Catalyst ParaView::PythonCatalyst VTK::CommonDataModel VTK::Python
          Python3::Python debrisflow_warnings)
set_target_properties(debrisflow_catalyst PROPERTIES
  PREFIX "lib" OUTPUT_NAME debrisflow_catalyst
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
# every symbol resolved at link time: a module that would fail to load fails to build
# ParaView's Python libraries leave libpython to the program, so the module names it
# (and the command loads it with RTLD_GLOBAL: Python's extension modules need its symbols)
target_link_options(debrisflow_catalyst PRIVATE -Wl,--no-undefined -Wl,--exclude-libs,ALL)
install(TARGETS debrisflow_catalyst LIBRARY DESTINATION lib/debrisflow)
