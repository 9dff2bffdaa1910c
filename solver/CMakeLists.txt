# solver/: the physics, the time loop, diagnostics, checkpoints. No VTK.
add_library(bubblebed_solver STATIC
  bed_height.cpp
  block_tridiagonal.cpp
  case.cpp
  case_fields.cpp
  cell_list.cpp
  checkpoint.cpp
  coupling.cpp
  disc_overlap.cpp
  dem.cpp
  derived.cpp
  diagnostics.cpp
  gas_interpolation.cpp
  gas_solver.cpp
  grid_porosity.cpp
  line_tdma.cpp
  local_porosity.cpp
  neighbour_list.cpp
  packing.cpp
  pressure_solver.cpp
  probes.cpp
  simulation.cpp
  run_analysis.cpp
  spectrum.cpp
)
target_include_directories(bubblebed_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bubblebed_solver PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
# GCC 12 warns falsely (maybe-uninitialized) inside Eigen kernels with -march=native.
set_source_files_properties(block_tridiagonal.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
