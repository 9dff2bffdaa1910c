# app/: the command line (CLI11). The CLI lives in a library so that the
# tests can drive it; main.cpp only forwards.
bubblebed_read_embedded(BUBBLEBED_DEFAULT_CASE ${PROJECT_SOURCE_DIR}/cases/vanwachem2001.toml)
configure_file(default_case.hpp.in ${PROJECT_BINARY_DIR}/generated/app/default_case.hpp @ONLY)

add_library(bubblebed_cli STATIC
  accuracy_ladder.cpp
  accuracy_statistics.cpp
  accuracy_study.cpp
  analyze_command.cpp
  bench_command.cpp
  case_file.cpp
  case_options.cpp
  child_runs.cpp
  cli.cpp
  pack_command.cpp
  render_command.cpp
  restart_case.cpp
  run_command.cpp
  run_lock.cpp
  run_outcome.cpp
  run_series_file.cpp
  run_snapshot.cpp
  run_statistics.cpp
  study_output.cpp
  study_command.cpp
  stress_map.cpp
  stress_outputs.cpp
  sweep_command.cpp
  sweep_points.cpp
  sweep_summary.cpp
  html_page.cpp
  markdown_html.cpp
  run_report.cpp
  sweep_report.cpp
)
# generated headers ("app/default_case.hpp") from the build tree
target_include_directories(bubblebed_cli PUBLIC ${PROJECT_SOURCE_DIR}
                                         PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(bubblebed_cli PUBLIC bubblebed_solver bubblebed_analysis bubblebed_render CLI11::CLI11)

add_executable(bubblebed main.cpp)
# bubblebed_glx_shim + ENABLE_EXPORTS: headless VTK over OSMesa (render/glx_shim.cpp).
target_link_libraries(bubblebed PRIVATE bubblebed_glx_shim bubblebed_cli)
set_target_properties(bubblebed PROPERTIES ENABLE_EXPORTS ON)
