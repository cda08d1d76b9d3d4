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

# Navigation functions: the measurements of docs/navigation.md (printed vs normalised vs
# pairwise); a program that prints tables, not a timing benchmark.
add_executable(nf_measure nf_measure.cpp)
target_link_libraries(nf_measure PRIVATE ltlc::control)
target_include_directories(nf_measure PRIVATE ${PROJECT_SOURCE_DIR})
ltlc_set_warnings(nf_measure)

# Codegen: generated step() and φ + ∇φ against the libraries (docs/benchmarks.md, "Codegen").
set(codegen_bench_headers)
foreach(spec IN ITEMS ${PROJECT_SOURCE_DIR}/specs/loizou2004.ltlc
                      ${CMAKE_CURRENT_SOURCE_DIR}/codegen/chain6.ltlc
                      ${CMAKE_CURRENT_SOURCE_DIR}/codegen/team6.ltlc)
  get_filename_component(stem ${spec} NAME_WE)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/codegen_gen)
  add_custom_command(OUTPUT ${gen}/${stem}_controller.h
    COMMAND ltlc codegen ${spec} -o ${gen} DEPENDS ltlc ${spec} VERBATIM)
  list(APPEND codegen_bench_headers ${gen}/${stem}_controller.h)
endforeach()
add_executable(codegen_bench codegen/codegen_bench.cpp ${codegen_bench_headers})
target_link_libraries(codegen_bench PRIVATE ltlc::pipeline benchmark::benchmark)
target_include_directories(codegen_bench PRIVATE ${PROJECT_SOURCE_DIR}
                           ${CMAKE_CURRENT_BINARY_DIR}/codegen_gen)
target_compile_definitions(codegen_bench PRIVATE LTLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ltlc_set_warnings(codegen_bench)
