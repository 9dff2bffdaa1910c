# solver/: the physics, the time loop, diagnostics, checkpoints. Eigen and
# OpenMP only, no VTK. One library; the folders are its layers, each
# including only the layers below it (README, "Architecture"):
#   util <- laws <- dem, spheres, gas <- coupling <- measures <- run;  config feeds run.
# Every include names its path from the project root ("solver/gas/grid.hpp").
add_library(bubblebed_solver STATIC
  dem/cell_list.cpp
  dem/dem.cpp
  dem/neighbour_list.cpp
  spheres/cell_grid.cpp
  spheres/sphere_dem.cpp
  spheres/sphere_neighbour_list.cpp
  gas/block_tridiagonal.cpp
  gas/gas_solver.cpp
  gas/line_tdma.cpp
  gas/momentum_assembly.cpp
  gas/pressure_equation.cpp
  gas/pressure_solver.cpp
  coupling/coupled_scheme.cpp
  coupling/interaction_scheme.cpp
  coupling/decoupled_scheme.cpp
  coupling/disc_overlap.cpp
  coupling/sphere_overlap.cpp
  coupling/gas_interpolation.cpp
  coupling/grid_porosity.cpp
  coupling/local_porosity.cpp
  measures/bed_height.cpp
  measures/bubbles.cpp
  measures/bubble_regions.cpp
  measures/bubble_tracker.cpp
  measures/circulation.cpp
  measures/gas_flux.cpp
  measures/probes.cpp
  config/validation.cpp
  config/case_keys.cpp
  config/case_toml.cpp
  config/derived.cpp
  config/startup_report.cpp
  run/bubble_recorder.cpp
  run/checkpoint.cpp
  run/diagnostics.cpp
  run/fluidization_curve.cpp
  run/guards.cpp
  run/module_parameters.cpp
  run/packing.cpp
  run/sphere_packing.cpp
  run/run_advice.cpp
  run/run_driver.cpp
  run/stop_request.cpp
  run/simulation.cpp
  run/thread_governor.cpp
  util/durable_file.cpp
  run/state_snapshot.cpp
)
target_include_directories(bubblebed_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bubblebed_solver PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen ZLIB::ZLIB)
# GCC 12 warns falsely (maybe-uninitialized) inside Eigen kernels with -march=native.
set_source_files_properties(gas/block_tridiagonal.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
