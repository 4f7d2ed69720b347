# Benchmarks: programs that print tables and judge their own ratio targets. They are registered
# with the `bench` label, which the default test presets exclude; run them with
# tests/bench/run_benchmarks.sh (which also generates the large inputs).
add_executable(syntax_bench syntax_bench.cpp)
target_link_libraries(syntax_bench PRIVATE mgf_lint mgf_warnings)

add_test(NAME bench.syntax COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh ${CMAKE_BINARY_DIR})
set_tests_properties(bench.syntax PROPERTIES LABELS bench TIMEOUT 1800)

# --jobs 2 against --jobs 1 over the whole corpus, in one process (see the source).
add_executable(lint_bench lint_bench.cpp)
target_link_libraries(lint_bench PRIVATE mgf_lint mgf_warnings)
add_test(NAME bench.lint_jobs COMMAND lint_bench ${MGF_CORPUS_DIR})
set_tests_properties(bench.lint_jobs PROPERTIES LABELS bench TIMEOUT 600)
