cmake_minimum_required(VERSION 3.20)
project(debrisflow VERSION 0.1.0 DESCRIPTION "SPH-HBP-DP debris-flow solver with in-situ analysis" LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build outside the source tree: cmake --preset release (see README.md)")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEBRISFLOW_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
# on by default: the build machine's vector width (AVX2, AVX-512) for the pair loops, the
# same results bit for bit; off (the `portable` preset) for binaries that must run on
# other processors, e.g. a cluster whose nodes differ from the machine that builds
option(DEBRISFLOW_NATIVE "Optimise for the build machine's processor (-march=native)" ON)
set(DEBRISFLOW_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FeatureSummary)
include(DebrisflowWarnings)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
include(DebrisflowParaView)   # ParaView's VTK (required) and its Catalyst (optional)

option(DEBRISFLOW_WITH_CATALYST "Build the ParaView Catalyst adaptor" ${DEBRISFLOW_PARAVIEW_CATALYST_FOUND})
if(DEBRISFLOW_WITH_CATALYST AND NOT DEBRISFLOW_PARAVIEW_CATALYST_FOUND)
  message(FATAL_ERROR "DEBRISFLOW_WITH_CATALYST=ON but ParaView's Catalyst components were not found")
endif()
add_feature_info(Catalyst DEBRISFLOW_WITH_CATALYST "in-situ pipelines through ParaView Catalyst (vtkCPProcessor)")
add_feature_info(NativeArch DEBRISFLOW_NATIVE "-march=native")

if(DEBRISFLOW_SANITIZE)
  add_compile_options(-fsanitize=${DEBRISFLOW_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${DEBRISFLOW_SANITIZE})
endif()
if(DEBRISFLOW_NATIVE)
  # wider vectors, the same arithmetic: no fused multiply-adds, so a native build's results
  # are bit for bit the portable build's (docs/performance.md, "Native builds")
  add_compile_options(-march=native -ffp-contract=off)
endif()
# sqrt is exact either way; without errno to set, the compiler may vectorise it (the
# pair loops' kernel factors, core/neighbour_batch.hpp)
add_compile_options(-fno-math-errno)

add_subdirectory(solver)
add_subdirectory(adaptors)
add_subdirectory(app)

if(DEBRISFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(bench)

feature_summary(WHAT ENABLED_FEATURES DISABLED_FEATURES PACKAGES_FOUND)
