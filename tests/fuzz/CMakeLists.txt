# Fuzz targets. With MGF_ENABLE_FUZZ (the `fuzz` preset, clang) they are libFuzzer binaries and
# `fuzz.*.smoke` runs each for a bounded time; otherwise they are linked with a replay driver and
# `fuzz.*.seeds` runs the committed seeds through them (also under the sanitizer preset).
set(MGF_FUZZ_SECONDS 60 CACHE STRING "Duration of each fuzz smoke test")
set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)

function(mgf_fuzz_target name source seed_dir)
  if(MGF_ENABLE_FUZZ)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE mgf_lint mgf_warnings)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
    add_test(NAME fuzz.${name}.smoke
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                     $<TARGET_FILE:${name}> -max_total_time=${MGF_FUZZ_SECONDS} -timeout=10
                     -rss_limit_mb=2048 -print_final_stats=1 ${work} ${seed_dir})
    set_tests_properties(fuzz.${name}.smoke PROPERTIES LABELS fuzz-smoke
                         TIMEOUT ${MGF_FUZZ_SECONDS}0 FIXTURES_REQUIRED fuzz-work)
  else()
    add_executable(${name}_replay ${source} seed_replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE mgf_lint mgf_warnings)
    add_test(NAME fuzz.${name}.seeds COMMAND $<TARGET_FILE:${name}_replay> ${seed_dir})
    set_tests_properties(fuzz.${name}.seeds PROPERTIES LABELS unit TIMEOUT 120)
  endif()
endfunction()

if(MGF_ENABLE_FUZZ)
  add_test(NAME fuzz.prepare COMMAND ${CMAKE_COMMAND} -E make_directory
           ${CMAKE_CURRENT_BINARY_DIR}/work/syntax_fuzz ${CMAKE_CURRENT_BINARY_DIR}/work/model_fuzz)
  set_tests_properties(fuzz.prepare PROPERTIES FIXTURES_SETUP fuzz-work LABELS fuzz-smoke)
endif()

mgf_fuzz_target(syntax_fuzz syntax_fuzz.cpp ${seeds}/syntax)
mgf_fuzz_target(model_fuzz model_fuzz.cpp ${seeds}/model)

# The language server's framing and dispatch (server/): byte streams as a client would send them.
mgf_fuzz_target(lsp_fuzz lsp_fuzz.cpp ${seeds}/lsp)
if(MGF_ENABLE_FUZZ)
  target_link_libraries(lsp_fuzz PRIVATE mgf_server)
  add_test(NAME fuzz.prepare.lsp COMMAND ${CMAKE_COMMAND} -E make_directory
           ${CMAKE_CURRENT_BINARY_DIR}/work/lsp_fuzz)
  set_tests_properties(fuzz.prepare.lsp PROPERTIES FIXTURES_SETUP fuzz-work LABELS fuzz-smoke)
else()
  target_link_libraries(lsp_fuzz_replay PRIVATE mgf_server)
endif()
