# app/: the command line (CLI11). cli.cpp holds the list of commands,
# command_line.cpp parses and runs them; one
# folder per command family (run, sweep, stress, study, analyze, bench,
# case) below it; what every command stands on in command/ (the Command
# interface, the exit codes and the guarded runner); child processes in
# jobs/. The commands live in a library so that the
# tests can drive them; main.cpp only forwards.
find_package(tomlplusplus REQUIRED)

add_library(bubblebed_cli STATIC
  analyze/analyze_command.cpp
  analyze/run_series_file.cpp
  analyze/run_statistics_files.cpp
  bench/bench_command.cpp
  bench/lammps_inputs.cpp
  bench/bench_pair.cpp
  case/case_command.cpp
  case/case_file.cpp
  case/case_options.cpp
  case/case_reference.cpp
  cli.cpp
  command_line.cpp
  command/command_words.cpp
  command/exit_code.cpp
  command/help_formatter.cpp
  command/version.cpp
  jobs/child_runs.cpp
  jobs/run_outcome.cpp
  run/live_view.cpp
  run/pack_command.cpp
  run/render_command.cpp
  run/restart_case.cpp
  run/run_command.cpp
  run/run_lock.cpp
  run/run_observers.cpp
  run/run_snapshot.cpp
  stress/stress_command.cpp
  stress/stress_outputs.cpp
  stress/stress_points.cpp
  study/accuracy_ladder.cpp
  study/accuracy_long_runs.cpp
  study/accuracy_study.cpp
  study/fluidization_study.cpp
  study/long_run.cpp
  study/pareto_plot.cpp
  study/study_command.cpp
  study/validation_rows.cpp
  study/validation_study.cpp
  sweep/summarize_command.cpp
  sweep/sweep_command.cpp
  sweep/sweep_points.cpp
)
target_include_directories(bubblebed_cli PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${PROJECT_BINARY_DIR})

# --version: the commit, rewritten only when it changes; the libraries' versions.
add_custom_target(bubblebed_commit_id
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/app/commit_id.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/commit_id.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/app/commit_id.hpp)
add_dependencies(bubblebed_cli bubblebed_commit_id)
set(build_type "${CMAKE_BUILD_TYPE}")
if(build_type STREQUAL "")
  set(build_type "no build type")
endif()
set_source_files_properties(command/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "BUBBLEBED_VERSION=\"${PROJECT_VERSION}\";BUBBLEBED_VTK_VERSION=\"${VTK_VERSION}\";BUBBLEBED_EIGEN_VERSION=\"${Eigen3_VERSION}\";BUBBLEBED_BUILD_TYPE=\"${build_type}\"")
target_link_libraries(bubblebed_cli PUBLIC bubblebed_solver bubblebed_analysis bubblebed_render
                                           bubblebed_report CLI11::CLI11
                                    PRIVATE tomlplusplus::tomlplusplus)

add_executable(bubblebed main.cpp)
# bubblebed_glx_shim + ENABLE_EXPORTS: headless VTK over OSMesa (render/glx_shim.cpp).
target_link_libraries(bubblebed PRIVATE bubblebed_glx_shim bubblebed_cli)
set_target_properties(bubblebed PROPERTIES ENABLE_EXPORTS ON)
