# Benchmarks: programs that print tables and judge their own ratio targets. They are registered
# with the `bench` label, which the default test presets exclude; run them with
# tests/bench/run_benchmarks.sh (which also generates the large inputs).
add_executable(syntax_bench syntax_bench.cpp)
target_link_libraries(syntax_bench PRIVATE mgf_lint mgf_warnings)

add_test(NAME bench.syntax COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh ${CMAKE_BINARY_DIR} syntax)
set_tests_properties(bench.syntax PROPERTIES LABELS bench TIMEOUT 1800)

# The language server as an editor drives it (tests/bench/lsp_bench.cpp): time to first
# diagnostics on the 100 MB mesh, edit-to-diagnostics latency, server memory.
add_executable(lsp_bench lsp_bench.cpp)
target_link_libraries(lsp_bench PRIVATE mgf_server mgf_warnings)
add_test(NAME bench.lsp COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh ${CMAKE_BINARY_DIR} lsp)
set_tests_properties(bench.lsp PROPERTIES LABELS bench TIMEOUT 3600)
