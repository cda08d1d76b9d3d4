# Benchmarks (outside CI): built with the `bench` preset only.
find_package(benchmark REQUIRED)

# Synthesis: pruning and Δ construction on generated automata (docs/benchmarks.md).
add_executable(synthesis_bench synthesis_bench.cpp)
target_link_libraries(synthesis_bench PRIVATE ltlc::synthesis benchmark::benchmark)
target_include_directories(synthesis_bench PRIVATE ${PROJECT_SOURCE_DIR})
ltlc_set_warnings(synthesis_bench)

# Control: φ + ∇φ cost per form and team size, and the paper's closed loop (docs/benchmarks.md).
add_executable(control_bench control_bench.cpp)
target_link_libraries(control_bench PRIVATE ltlc::control benchmark::benchmark)
target_include_directories(control_bench PRIVATE ${PROJECT_SOURCE_DIR})
ltlc_set_warnings(control_bench)
