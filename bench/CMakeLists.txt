# Benchmarks: small executables that print figures (not timed tests).
#   bench_gas: one gas step (SIMPLER) on the paper's 20 x 108 grid
add_executable(bench_gas bench_gas.cpp)
target_link_libraries(bench_gas PRIVATE bubblebed_solver)
#   bench_render: ms per 1280 x 720 frame of each scene (4080 particles)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE bubblebed_glx_shim bubblebed_render)
set_target_properties(bench_render PROPERTIES ENABLE_EXPORTS ON)
#   bench_coupling: the coupling kernels on the settled default bed
add_executable(bench_coupling bench_coupling.cpp)
target_link_libraries(bench_coupling PRIVATE bubblebed_solver)
#   bench_run: the solver alone (no diagnostics, no output), wall time per simulated second
#   (case options parsed as the app parses them: bubblebed_cli)
add_executable(bench_run bench_run.cpp)
target_link_libraries(bench_run PRIVATE bubblebed_glx_shim bubblebed_cli)
set_target_properties(bench_run PROPERTIES ENABLE_EXPORTS ON)
