# solver/: the physics, the time loop, diagnostics, checkpoints. No VTK.
add_library(bubblebed_solver STATIC
  bed_height.cpp
  case.cpp
  case_fields.cpp
  cell_list.cpp
  checkpoint.cpp
  dem.cpp
  derived.cpp
  neighbour_list.cpp
  packing.cpp
)
target_include_directories(bubblebed_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bubblebed_solver PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
