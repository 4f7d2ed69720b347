# Test tree. Labels: unit (fast, in-process), golden (mgflint output against reviewed files),
# e2e (real editor clients), vscode (the VS Code extension and the TextMate grammar, with Node),
# corpus (the real-world scenes in ../shared/corpus), fuzz-smoke, bench (never run by default).
set(MGF_CORPUS_DIR "${MGF_SOURCE_ROOT}/../shared/corpus" CACHE PATH "Real-world MGF corpus")
set(MGF_SHARED_DIR "${MGF_SOURCE_ROOT}/../shared" CACHE PATH "Shared reference material")

if(MGF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)

  add_library(mgf_test_support STATIC support/diagnostics_matchers.cpp support/scene.cpp)
  target_include_directories(mgf_test_support PUBLIC ${MGF_SOURCE_ROOT})
  target_link_libraries(mgf_test_support PUBLIC mgf_grammar GTest::gtest PRIVATE mgf_warnings)
  target_compile_definitions(mgf_test_support PUBLIC
    MGF_SOURCE_DIR="${MGF_SOURCE_ROOT}"
    MGF_CORPUS_DIR="${MGF_CORPUS_DIR}"
    MGF_SHARED_DIR="${MGF_SHARED_DIR}")

  # Test code is compiled at -O1 in the optimised configurations: it spends its time in the
  # libraries it links (built as configured), while -O3 on some seventy test files costs about a
  # third more compile time, which CI pays twice.
  set(MGF_TEST_OPT $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  target_compile_options(mgf_test_support PRIVATE ${MGF_TEST_OPT})

  # mgf_unit_test(NAME SOURCES... [LIBS libs...] [LABEL label])
  function(mgf_unit_test name)
    cmake_parse_arguments(T "" "LABEL" "LIBS" ${ARGN})
    if(NOT T_LABEL)
      set(T_LABEL unit)
    endif()
    add_executable(${name} ${T_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE mgf_test_support GTest::gtest_main mgf_warnings ${T_LIBS})
    target_compile_options(${name} PRIVATE ${MGF_TEST_OPT})
    gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT 120
                         DISCOVERY_TIMEOUT 60)
  endfunction()

  add_subdirectory(grammar)
  add_subdirectory(model)
  add_subdirectory(lint)
  add_subdirectory(corpus)
  add_subdirectory(numerics)
  add_subdirectory(server)
  add_subdirectory(e2e)
  add_subdirectory(vscode)
  if(MGF_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
endif()

add_subdirectory(fuzz)
