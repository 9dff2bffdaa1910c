# Benchmarks: small executables that print figures (not timed tests).
#   bench_gas: one gas step (SIMPLER) on the paper's 20 x 108 grid
add_executable(bench_gas bench_gas.cpp)
target_link_libraries(bench_gas PRIVATE bubblebed_solver)
