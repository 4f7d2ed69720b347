# Benchmarks: programs that print tables and judge their own ratio targets. They are registered
# with the `bench` label, which the default test presets exclude; run them with
# tests/bench/run_benchmarks.sh (which also generates the large inputs) and
# tests/bench/accuracy.sh (the accuracy/time tables and plots of ACCURACY.md).
add_executable(syntax_bench syntax_bench.cpp)
target_link_libraries(syntax_bench PRIVATE mgf_lint mgf_warnings)

add_test(NAME bench.syntax COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh ${CMAKE_BINARY_DIR} syntax)
set_tests_properties(bench.syntax PROPERTIES LABELS bench TIMEOUT 1800)

add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE mgf_lint mgf_warnings)

# Accuracy against time for the numerics (tests/bench/ACCURACY.md).
find_path(GMPXX_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
foreach(b tessellation color predicate number transform)
  add_executable(${b}_bench ${b}_bench.cpp)
  target_link_libraries(${b}_bench PRIVATE mgf_grammar mgf_warnings)
endforeach()
target_link_libraries(predicate_bench PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_include_directories(predicate_bench PRIVATE ${GMPXX_INCLUDE_DIR})

add_test(NAME bench.accuracy COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/accuracy.sh ${CMAKE_BINARY_DIR})
set_tests_properties(bench.accuracy PROPERTIES LABELS bench TIMEOUT 1800)

# The language server as an editor drives it (tests/bench/lsp_bench.cpp): time to first
# diagnostics on the 100 MB mesh, edit-to-diagnostics latency, server memory.
add_executable(lsp_bench lsp_bench.cpp)
target_link_libraries(lsp_bench PRIVATE mgf_server mgf_warnings)
add_test(NAME bench.lsp COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh ${CMAKE_BINARY_DIR} lsp)
set_tests_properties(bench.lsp PROPERTIES LABELS bench TIMEOUT 3600)
# --jobs 2 against --jobs 1 over the whole corpus, in one process (see the source).
add_executable(lint_bench lint_bench.cpp)
target_link_libraries(lint_bench PRIVATE mgf_lint mgf_warnings)
add_test(NAME bench.lint_jobs COMMAND lint_bench ${MGF_CORPUS_DIR})
set_tests_properties(bench.lint_jobs PROPERTIES LABELS bench TIMEOUT 600)
