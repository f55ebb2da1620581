# marionette-bench: Google Benchmark cases, one executable from every bench_*.cpp here.
# Sizes are in the case names (BM_SkinPositions/1000000); per-item figures are counters
# (per_joint, per_vertex, ...: time per item). Run: tools/dev.sh bench [--benchmark_filter=...].
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: marionette-bench is not built (apt install libbenchmark-dev)")
  return()
endif()

file(GLOB MARIONETTE_BENCH_SOURCES CONFIGURE_DEPENDS bench_*.cpp)
add_executable(marionette-bench ${MARIONETTE_BENCH_SOURCES})
target_link_libraries(marionette-bench PRIVATE benchmark::benchmark benchmark::benchmark_main
                      marionette_kinematics marionette_warnings)
# Model-level cases (mesh deformation, weights) are added by other files; link the model when
# this build has it.
if(TARGET marionette_model)
  target_link_libraries(marionette-bench PRIVATE marionette_model)
endif()
set_target_properties(marionette-bench PROPERTIES AUTOMOC OFF)

# Reference points for the FK figures: Orocos KDL's chain solver (optional).
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_include_directories(marionette-bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(marionette-bench PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(marionette-bench PRIVATE MARIONETTE_BENCH_HAVE_KDL)
endif()

# Reference point for the MS3D read figures (bench_ms3dread.cpp): Assimp's MS3D importer
# (optional, libassimp-dev).
find_package(assimp CONFIG QUIET)
if(TARGET assimp::assimp)
  target_link_libraries(marionette-bench PRIVATE assimp::assimp)
  target_compile_definitions(marionette-bench PRIVATE MARIONETTE_BENCH_HAVE_ASSIMP)
endif()

# marionette-viewport-bench: the 3D views (first frame of the largest MS3D, orbiting 1M
# triangles). Separate because it needs a display (dev.sh bench runs it under xvfb-run).
if(TARGET marionette_editor)
  add_executable(marionette-viewport-bench viewport/bench_viewport.cpp)
  target_link_libraries(marionette-viewport-bench PRIVATE benchmark::benchmark marionette_editor
                        Qt6::Test marionette_warnings)
  set_target_properties(marionette-viewport-bench PROPERTIES AUTOMOC OFF)
  # Reference point for the navigation proxy (BM_NavigationProxy): meshoptimizer's simplifiers
  # (optional, libmeshoptimizer-dev).
  find_package(meshoptimizer CONFIG QUIET)
  if(TARGET meshoptimizer::meshoptimizer)
    target_link_libraries(marionette-viewport-bench PRIVATE meshoptimizer::meshoptimizer)
    target_compile_definitions(marionette-viewport-bench PRIVATE
                               MARIONETTE_BENCH_HAVE_MESHOPTIMIZER)
  endif()
endif()
